// expect-compile
// Positive control of the compile-fail tests: the shipped policies and a minimal user kernel,
// backend-free contact law and the three solvers built from them pass every contract check,
// compiled by the same command as the failing cases beside it.
#include <cmath>

#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/contact_law_concept.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/linear_spring_dashpot.hpp"
#include "sphdem/dem/no_contact.hpp"
#include "sphdem/exec/backend_concept.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernel_concept.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/drucker_prager.hpp"
#include "sphdem/soil/linear_elastic.hpp"
#include "sphdem/soil/solver.hpp"

using namespace sphdem;

// A user kernel of another template shape (Dim is not deducible): the shape check is skipped.
template <class Real>
struct GaussLike2D {
  static constexpr Real support = 3;
  static constexpr const char* name = "gauss_like_2d";
  SPHDEM_INLINE static Real value(Real r, Real h) { return std::exp(-(r * r) / (h * h)) / (Real(3.14159265358979) * h * h); }
  SPHDEM_INLINE static Real grad_factor(Real r, Real h) { return Real(-2) / (h * h) * value(r, h); }
};

static_assert(kernel::is_kernel_v<kernel::WendlandC2<2, double>, double, 2>);
static_assert(kernel::is_kernel_v<kernel::WendlandC4<3, float>, float, 3>);
static_assert(kernel::is_kernel_v<kernel::CubicSpline<3, double>, double, 3>);
static_assert(kernel::is_kernel_v<GaussLike2D<double>, double, 2>);
static_assert(!kernel::is_kernel_v<kernel::WendlandC2<3, double>, double, 2>);  // wrong Dim
static_assert(!kernel::is_kernel_v<kernel::WendlandC2<2, float>, double, 2>);   // wrong Real
static_assert(exec::is_backend_v<exec::Serial>);
static_assert(!exec::is_backend_v<int>);
static_assert(dem::is_contact_law_v<dem::HertzMindlin<>, double>);
static_assert(dem::is_contact_law_v<dem::HertzMindlin<dem::damping::KuwabaraKono, dem::friction::Coulomb>, float>);
static_assert(dem::is_contact_law_v<dem::LinearSpringDashpot<>, double>);
static_assert(dem::is_contact_law_v<dem::NoContact, double>);
static_assert(!dem::is_contact_law_v<int, double>);

using Soil = soil::SoilSolver<GaussLike2D<double>, soil::DruckerPrager<>, exec::Serial, double, 2>;
using Rigid = dem::RigidBodySystem<dem::LinearSpringDashpot<>, exec::Serial, float>;
using Coupled = Solver<kernel::WendlandC2<3, double>, soil::LinearElastic, dem::HertzMindlin<>, exec::Serial, double, 3>;
using SoilOnly = Solver<kernel::CubicSpline<2, double>, soil::LinearElastic, dem::NoContact, exec::Serial, double, 2>;

int main() { return static_cast<int>(sizeof(Soil) + sizeof(Rigid) + sizeof(Coupled) + sizeof(SoilOnly)) == 0; }
