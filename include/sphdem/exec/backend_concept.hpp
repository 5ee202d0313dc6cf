#pragma once
/// \file
/// \brief The execution-backend contract, checked at compile time with messages that say
/// what to provide (the solvers' entry points instantiate `BackendCheck`).
///
/// A backend (serial.hpp, tbb.hpp, thrust.hpp) is a stateless type with
/// \code
///   struct MyBackend {
///     template <class T> using vector = ...;        // contiguous memory: size(), resize(n)
///     static constexpr const char* name;            // written to run summaries
///     static constexpr bool on_device;              // memory not addressable from the host
///     template <class T> static T* ptr(vector<T>&);              // and const T* ptr(const vector<T>&)
///     template <class T> static std::vector<T> to_host(const vector<T>&);
///     template <class T> static void from_host(vector<T>&, const std::vector<T>&);
///     template <class T> static void fill(vector<T>&, const T&);
///     template <class F> static void for_each(std::size_t n, F f);                // f(int i)
///     template <class T, class F, class Op> static T reduce(std::size_t n, T init, F f, Op op);
///     template <class T> static void exclusive_scan(const vector<T>&, vector<T>&, T init);
///     template <class K, class V> static void sort_by_key(vector<K>&, vector<V>&);
///   };
/// \endcode
/// Optional: `static void wait()`, returning once the loops queued so far have run (a device
/// backend that queues work; exec::wait_for calls it where it exists).
/// The check uses `int` elements, `std::uint32_t`/`std::uint64_t` keys and `Index` values (the
/// cell grid's), and probe functors that are declared only (nothing runs).
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "sphdem/core/detect.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/exec/ops.hpp"

namespace sphdem::exec {

namespace detail {
/// Stand-ins for the loop bodies: declared, never defined (the check is unevaluated).
struct ForEachProbe {
  void operator()(int) const;
};
struct ReduceProbe {
  int operator()(int) const;
};

template <class E>
using vector_t = typename E::template vector<int>;
template <class E>
using name_t = decltype(E::name);
template <class E>
using on_device_t = decltype(E::on_device);
template <class E>
using size_t_ = decltype(std::declval<const vector_t<E>&>().size());
template <class E>
using resize_t = decltype(std::declval<vector_t<E>&>().resize(std::size_t{}));
template <class E>
using ptr_t = decltype(E::ptr(std::declval<vector_t<E>&>()));
template <class E>
using cptr_t = decltype(E::ptr(std::declval<const vector_t<E>&>()));
template <class E>
using to_host_t = decltype(E::to_host(std::declval<const vector_t<E>&>()));
template <class E>
using from_host_t = decltype(E::from_host(std::declval<vector_t<E>&>(), std::declval<const std::vector<int>&>()));
template <class E>
using fill_t = decltype(E::fill(std::declval<vector_t<E>&>(), std::declval<const int&>()));
template <class E>
using for_each_t = decltype(E::for_each(std::size_t{}, ForEachProbe{}));
template <class E>
using reduce_t = decltype(E::reduce(std::size_t{}, int{}, ReduceProbe{}, Plus{}));
template <class E>
using scan_t = decltype(E::exclusive_scan(std::declval<const vector_t<E>&>(), std::declval<vector_t<E>&>(), int{}));
template <class E, class K>
using sort_t = decltype(E::sort_by_key(std::declval<typename E::template vector<K>&>(),
                                       std::declval<typename E::template vector<Index>&>()));

template <template <class...> class Op, class E>
constexpr bool has() {
  if constexpr (sphdem::detail::is_detected_v<vector_t, E>) return sphdem::detail::is_detected_v<Op, E>;
  else return true;  // reported once, as the missing vector
}
template <class To, template <class...> class Op, class E>
constexpr bool has_convertible() {
  if constexpr (sphdem::detail::is_detected_v<vector_t, E>) return sphdem::detail::is_detected_convertible_v<To, Op, E>;
  else return true;
}
template <class E>
constexpr bool sorts() {
  if constexpr (sphdem::detail::is_detected_v<vector_t, E>)
    return sphdem::detail::is_detected_v<sort_t, E, std::uint32_t> && sphdem::detail::is_detected_v<sort_t, E, std::uint64_t>;
  else return true;
}
}  // namespace detail

/// True when E satisfies the backend contract (no errors).
template <class E>
inline constexpr bool is_backend_v =
    sphdem::detail::is_detected_v<detail::vector_t, E> &&
    sphdem::detail::is_detected_convertible_v<const char*, detail::name_t, E> &&
    sphdem::detail::is_detected_convertible_v<bool, detail::on_device_t, E> && detail::has<detail::size_t_, E>() &&
    detail::has<detail::resize_t, E>() && detail::has_convertible<int*, detail::ptr_t, E>() &&
    detail::has_convertible<const int*, detail::cptr_t, E>() &&
    detail::has_convertible<std::vector<int>, detail::to_host_t, E>() && detail::has<detail::from_host_t, E>() &&
    detail::has<detail::fill_t, E>() && sphdem::detail::is_detected_v<detail::for_each_t, E> &&
    sphdem::detail::is_detected_convertible_v<int, detail::reduce_t, E> && detail::has<detail::scan_t, E>() &&
    detail::sorts<E>();

namespace detail {
template <class E>
using wait_t = decltype(E::wait());
}  // namespace detail

/// Waits for the backend's queued loops (E::wait(), where E has it; host backends run them
/// before returning). For timing a stage, not for correctness: copies to the host wait anyway.
template <class E>
void wait_for() {
  if constexpr (sphdem::detail::is_detected_v<detail::wait_t, E>) E::wait();
}

/// \brief Instantiating `BackendCheck<E>::value` reports, one `static_assert` per missing
/// piece, what the backend E lacks.
template <class E>
struct BackendCheck {
  static_assert(sphdem::detail::is_detected_v<detail::vector_t, E>,
                "sphdem backend: provide `template <class T> using vector = ...` (the backend's contiguous memory)");
  static_assert(sphdem::detail::is_detected_convertible_v<const char*, detail::name_t, E>,
                "sphdem backend: provide `static constexpr const char* name` (written to run summaries)");
  static_assert(sphdem::detail::is_detected_convertible_v<bool, detail::on_device_t, E>,
                "sphdem backend: provide `static constexpr bool on_device` (true when host code cannot read its memory)");
  static_assert(detail::has<detail::size_t_, E>() && detail::has<detail::resize_t, E>(),
                "sphdem backend: `vector<T>` must have `size()` and `resize(std::size_t)`");
  static_assert(detail::has_convertible<int*, detail::ptr_t, E>() && detail::has_convertible<const int*, detail::cptr_t, E>(),
                "sphdem backend: provide `template <class T> static T* ptr(vector<T>&)` and the `const T*` overload "
                "(raw pointers captured into loops)");
  static_assert(detail::has_convertible<std::vector<int>, detail::to_host_t, E>(),
                "sphdem backend: provide `template <class T> static std::vector<T> to_host(const vector<T>&)`");
  static_assert(detail::has<detail::from_host_t, E>(),
                "sphdem backend: provide `template <class T> static void from_host(vector<T>&, const std::vector<T>&)`");
  static_assert(detail::has<detail::fill_t, E>(),
                "sphdem backend: provide `template <class T> static void fill(vector<T>&, const T&)`");
  static_assert(sphdem::detail::is_detected_v<detail::for_each_t, E>,
                "sphdem backend: provide `template <class F> static void for_each(std::size_t n, F f)` calling f(int i) "
                "for i in [0, n)");
  static_assert(sphdem::detail::is_detected_convertible_v<int, detail::reduce_t, E>,
                "sphdem backend: provide `template <class T, class F, class Op> static T reduce(std::size_t n, T init, F f, "
                "Op op)` returning op over init and f(i)");
  static_assert(detail::has<detail::scan_t, E>(),
                "sphdem backend: provide `template <class T> static void exclusive_scan(const vector<T>& in, vector<T>& out, "
                "T init)`");
  static_assert(detail::sorts<E>(),
                "sphdem backend: provide `template <class K, class V> static void sort_by_key(vector<K>& keys, vector<V>& "
                "values)` (stable; used with unsigned 32- and 64-bit keys)");
  static constexpr bool value = is_backend_v<E>;
};

}  // namespace sphdem::exec
