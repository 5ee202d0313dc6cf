// expect: sphdem backend: provide .template <class T, class F, class Op> static T reduce\(std::size_t n, T init, F f, Op op\).
// A user backend that forgot reduce: the contract names it at the solver's entry.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/linear_elastic.hpp"
#include "sphdem/soil/solver.hpp"

struct NoReduce : sphdem::exec::detail::HostMemory {
  static constexpr const char* name = "no_reduce";
  template <class T>
  static void fill(vector<T>& v, const T& value) { std::fill(v.begin(), v.end(), value); }
  template <class F>
  static void for_each(std::size_t n, F f) {
    for (std::size_t i = 0; i < n; ++i) f(static_cast<int>(i));
  }
  template <class T>
  static void exclusive_scan(const vector<T>& in, vector<T>& out, T init) {
    out.resize(in.size());
    std::exclusive_scan(in.begin(), in.end(), out.begin(), init);
  }
  template <class K, class V>
  static void sort_by_key(vector<K>& keys, vector<V>& values) { sphdem::exec::Serial::sort_by_key(keys, values); }
};

using S = sphdem::soil::SoilSolver<sphdem::kernel::WendlandC2<2, double>, sphdem::soil::LinearElastic, NoReduce, double, 2>;
int main() { return static_cast<int>(sizeof(S)); }
