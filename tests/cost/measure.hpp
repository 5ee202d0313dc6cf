#pragma once
// The column scene of cost_scenes.hpp built in a solver and stepped: the arrays it holds
// (analysis::soil_storage) and the heap bytes it really holds (heap_counter.hpp). Brings in
// heap_counter.hpp: include it in exactly one translation unit of a binary.
#include <type_traits>
#include <utility>

#include "cost_scenes.hpp"
#include "heap_counter.hpp"
#include "sphdem/analysis/memory.hpp"

namespace cost {

struct Measured {
  sphdem::analysis::Storage storage;  ///< the soil solver's arrays
  long long heap = 0;                 ///< heap bytes the whole solver holds
};

/// Solver S (soil-only or coupled) on the column scene after `steps` steps.
template <class S>
Measured measure(bool energy, int steps = 3, bool consistent_walls = false) {
  using Sp = std::remove_reference_t<decltype(soil_part(std::declval<S&>()))>;
  auto p = params<typename Sp::Params>(scene_dx<Sp::dim>());
  p.consistent_walls = consistent_walls;
  Measured m;
  const long long before = live_heap_bytes().load();
  {
    S s(p);
    build(soil_part(s));
    if (energy) s.enable_energy();
    for (int k = 0; k < steps; ++k) s.step(s.stable_dt());
    m.heap = live_heap_bytes().load() - before;
    m.storage = sphdem::analysis::soil_storage(soil_part(s));
  }
  return m;
}

}  // namespace cost
