// Rock content for 5, 10 and 15 % in the paper's body, seeds 1-10 (issue 5; method.md section 1:
// the paper reaches errors under 1 %, the goal here is under 0.5 % for every seed).
#include <doctest/doctest.h>

#include "sphdem/model/mixture.hpp"

#include <cstdio>

using namespace sphdem;
using namespace sphdem::model;

TEST_CASE("rock content 5/10/15 % with sizes [1.5, 2.5] m: error < 0.5 % for seeds 1-10") {
  const RockLibrary lib = load_rock_library();
  const Slope3D s = default_paper_slope();
  ParticleOptions po;
  po.dx = 0.3;
  po.side_walls = false;
  for (double content : {0.05, 0.10, 0.15})
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      RockOptions ro;
      ro.content = content;
      ro.seed = seed;
      CAPTURE(content);
      CAPTURE(seed);
      const MixtureModel M = build_mixture(s, lib, ro, po);
      const double e_mesh = std::abs(M.content_mesh - content) / content;
      const double e_part = std::abs(M.content_particles - content) / content;
      std::printf("content %.2f seed %2llu: %2zu rocks, mesh %.5f (err %.3f %%), particles %.5f (err %.3f %%)\n",
                  content, static_cast<unsigned long long>(seed), M.rocks.size(), M.content_mesh, 100 * e_mesh,
                  M.content_particles, 100 * e_part);
      CHECK(e_mesh < 0.005);
      CHECK(e_part < 0.005);
      for (const auto& r : M.rocks) {
        CHECK(r.diameter >= 1.5 - 1e-9);
        CHECK(r.diameter <= 2.5 + 1e-9);
      }
    }
}
