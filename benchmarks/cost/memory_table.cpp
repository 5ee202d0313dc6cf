// Bytes per particle of each policy combination (issue 15 part 4), printed as the Markdown
// tables of docs/performance.md ("What a scene pays for"). Each solver is the column scene of
// cost_scenes.hpp after 5 steps on the Serial backend; its bytes are counted by
// analysis::soil_storage (capacity x element size of every array) and checked against the
// heap bytes it really holds (heap_counter.hpp): the program fails where they differ.
// Run: sphdem_cost_memory
#include "measure.hpp"  // heap_counter.hpp: the one translation unit of this binary

#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/no_contact.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/solver.hpp"

namespace {
using namespace sphdem;
using Exec = exec::Serial;

template <class Model, class Real, int Dim, class... Opt>
using Soil = soil::SoilSolver<kernel::WendlandC2<Dim, Real>, Model, Exec, Real, Dim, Opt...>;
template <class Model, class Real, int Dim, class Contact>
using Coupled = Solver<kernel::WendlandC2<Dim, Real>, Model, Contact, Exec, Real, Dim>;

bool g_ok = true;

template <class S>
cost::Measured measure(bool energy, bool consistent_walls = false) {
  const cost::Measured m = cost::measure<S>(energy, 5, consistent_walls);
  if (!cost::IsCoupled<S>::value && m.heap != static_cast<long long>(m.storage.total())) {
    std::fprintf(stderr, "sphdem_cost_memory: counted %zu bytes, the heap holds %lld\n", m.storage.total(), m.heap);
    g_ok = false;
  }
  return m;
}

template <class Model, class... Opt>
void model_row(const char* name, bool energy, bool cw = false) {
  std::printf("| %s | %s", name, energy ? "on" : "off");
  const cost::Measured r[4] = {
      measure<Soil<Model, float, 2, Opt...>>(energy, cw), measure<Soil<Model, double, 2, Opt...>>(energy, cw),
      measure<Soil<Model, float, 3, Opt...>>(energy, cw), measure<Soil<Model, double, 3, Opt...>>(energy, cw)};
  for (const auto& m : r) std::printf(" | %.1f", m.storage.per_particle());
  std::printf(" |\n");
}

void breakdown() {
  const cost::Measured r[2] = {measure<Soil<cost::DPSoft, double, 2>>(true), measure<Soil<cost::DPSoft, double, 3>>(true)};
  std::printf("\n| array | 2D double | 3D double |\n|---|---|---|\n");
  for (const auto& f : r[1].storage.fields) {
    std::printf("| %s", f.name.c_str());
    for (const auto& m : r)
      std::printf(" | %.1f", double(m.storage.bytes(f.name)) / double(m.storage.particles));
    std::printf(" |\n");
  }
  std::printf("| total | %.1f | %.1f |\n", r[0].storage.per_particle(), r[1].storage.per_particle());
  std::printf("\nparticles: 2D %zu, 3D %zu (soil and wall)\n", r[0].storage.particles, r[1].storage.particles);
}

template <class Real, int Dim, class Contact>
void coupled_row(const char* name) {
  const cost::Measured a = measure<Soil<cost::DP, Real, Dim>>(false);
  const cost::Measured b = measure<Coupled<cost::DP, Real, Dim, Contact>>(false);
  const bool same_soil = a.storage.total() == b.storage.total();
  std::printf("| %dD %s | %s | %lld | %lld | %lld | %s |\n", Dim, std::is_same_v<Real, float> ? "float" : "double", name,
              a.heap, b.heap, b.heap - a.heap, same_soil ? "yes" : "NO");
  if (!same_soil) g_ok = false;
}
}  // namespace

int main() {
  std::printf("Bytes per particle (soil and wall particles), column scenes, Serial, after 5 steps\n\n");
  std::printf("| model | energy | 2D float | 2D double | 3D float | 3D double |\n|---|---|---|---|---|---|\n");
  for (bool e : {false, true}) {
    model_row<cost::LE>("linear elastic", e);
    model_row<cost::DP>("Drucker-Prager", e);
    model_row<cost::DPSoft>("Drucker-Prager + softening", e);
    model_row<cost::MuI>("mu(I)", e);
  }
  model_row<cost::DP>("Drucker-Prager, consistent walls", false, true);
  model_row<cost::DP, soil::option::CellSweep>("Drucker-Prager, option::CellSweep (no lists)", false);
  model_row<cost::DP, soil::option::RecordOnTheFly>("Drucker-Prager, option::RecordOnTheFly (no stored records)", false);
  model_row<cost::DP, soil::option::CellSweep, soil::option::RecordOnTheFly>(
      "Drucker-Prager, CellSweep + RecordOnTheFly (the lean layout)", false);
  breakdown();
  std::printf("\nDrucker-Prager, energy off: heap bytes of the whole solver\n\n");
  std::printf("| scene | coupled as | soil solver | coupled, no body | difference | same soil arrays |\n"
              "|---|---|---|---|---|---|\n");
  coupled_row<float, 2, dem::NoContact>("NoContact");
  coupled_row<double, 2, dem::NoContact>("NoContact");
  coupled_row<float, 3, dem::NoContact>("NoContact");
  coupled_row<double, 3, dem::NoContact>("NoContact");
  // (float: dem/quaternion.hpp does not compile with Real = float, cos(a / 2) narrows.)
  coupled_row<double, 3, dem::HertzMindlin<>>("HertzMindlin, no body");
  if (!g_ok) {
    std::fprintf(stderr, "sphdem_cost_memory: a count differs (see above)\n");
    return 1;
  }
  return 0;
}
