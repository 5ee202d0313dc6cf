#pragma once
/// \file
/// \brief The detection idiom (C++17) used by the policy contracts: is an expression valid?
///
/// `is_detected_v<Op, Args...>` is true when the alias `Op<Args...>` names a type;
/// `is_detected_convertible_v<To, Op, Args...>` also asks that this type converts to `To`.
/// The policy checkers (kernel/kernel_concept.hpp, exec/backend_concept.hpp,
/// dem/contact_law_concept.hpp) build one readable `static_assert` on each.
#include <type_traits>

namespace sphdem::detail {

template <class Void, template <class...> class Op, class... Args>
struct detector : std::false_type {
  using type = void;
};
template <template <class...> class Op, class... Args>
struct detector<std::void_t<Op<Args...>>, Op, Args...> : std::true_type {
  using type = Op<Args...>;
};

template <template <class...> class Op, class... Args>
inline constexpr bool is_detected_v = detector<void, Op, Args...>::value;

/// The detected type, void when the expression is invalid.
template <template <class...> class Op, class... Args>
using detected_t = typename detector<void, Op, Args...>::type;

template <class To, template <class...> class Op, class... Args>
inline constexpr bool is_detected_convertible_v =
    is_detected_v<Op, Args...> && std::is_convertible_v<detected_t<Op, Args...>, To>;

template <class Expected, template <class...> class Op, class... Args>
inline constexpr bool is_detected_exact_v = is_detected_v<Op, Args...> && std::is_same_v<detected_t<Op, Args...>, Expected>;

}  // namespace sphdem::detail
