#pragma once
/// \file
/// \brief A 2D slope section extruded over a width, its sliding body (the soil above a slip
/// circle), the house at the toe, and the paper's default slope. Coordinates: x along the
/// section, y across the width (0..width), z up (the section's y).
#include "sphdem/geometry/mesh.hpp"
#include "sphdem/model/bishop.hpp"
#include "sphdem/model/slope_profile.hpp"

#include <cmath>
#include <limits>
#include <optional>

namespace sphdem::model {

/// \brief The soil above a slip circle, extruded over y in [0, width].
class SlidingBody {
 public:
  SlidingBody() = default;
  SlidingBody(Polyline ground, Circle circle, double x_entry, double x_exit, double width)
      : ground_(std::move(ground)), c_(circle), xa_(x_entry), xb_(x_exit), w_(width) {
    if (!(width > 0)) throw std::invalid_argument("SlidingBody: width must be > 0");
    if (!(x_exit > x_entry)) throw std::invalid_argument("SlidingBody: x_exit must exceed x_entry");
  }

  /// Cross-section area between ground and arc (composite Simpson, 4000 intervals).
  double area() const {
    const int n = 4000;
    const double h = (xb_ - xa_) / n;
    double s = 0;
    for (int i = 0; i <= n; ++i) {
      const double x = xa_ + i * h;
      const double t = std::max(0.0, ground_(x) - arc(x));
      s += t * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
    }
    return s * h / 3.0;
  }
  double volume() const { return area() * w_; }

  /// Signed clearance: distance to the nearest bounding surface (slip circle, ground, side
  /// planes) inside the body, negative outside.
  double clearance(const Eigen::Vector3d& p) const {
    const double x = p.x(), z = p.z();
    const double d_circle = c_.r - std::hypot(x - c_.xc, z - c_.yc);
    const double d_ground = ground_signed_distance(x, z);
    return std::min({d_circle, d_ground, p.y(), w_ - p.y()});
  }
  bool contains(const Eigen::Vector3d& p) const {
    return p.y() >= 0 && p.y() <= w_ && p.x() >= xa_ && p.x() <= xb_ && p.z() <= ground_(p.x()) && p.z() >= arc(p.x());
  }
  geometry::Aabb box() const {
    geometry::Aabb b;
    double zlo = std::numeric_limits<double>::infinity(), zhi = -zlo;
    for (int i = 0; i <= 400; ++i) {
      const double x = xa_ + (xb_ - xa_) * i / 400.0;
      zlo = std::min(zlo, arc(x));
      zhi = std::max(zhi, ground_(x));
    }
    for (const auto& p : ground_.points())
      if (p.x() > xa_ && p.x() < xb_) zhi = std::max(zhi, p.y());
    b.extend(Eigen::Vector3d(xa_, 0, zlo));
    b.extend(Eigen::Vector3d(xb_, w_, zhi));
    return b;
  }
  /// Lower bound of the body at x: the slip circle (clamped to the circle's extent).
  double arc(double x) const {
    const double d = c_.r * c_.r - (x - c_.xc) * (x - c_.xc);
    return c_.yc - std::sqrt(std::max(0.0, d));
  }
  const Circle& circle() const { return c_; }
  const Polyline& ground() const { return ground_; }
  double x_entry() const { return xa_; }
  double x_exit() const { return xb_; }
  double width() const { return w_; }

 private:
  /// Distance from (x, z) to the ground polyline, positive below it.
  double ground_signed_distance(double x, double z) const {
    const auto& P = ground_.points();
    double d = std::numeric_limits<double>::infinity();
    const Eigen::Vector2d q(x, z);
    for (std::size_t i = 0; i + 1 < P.size(); ++i) {
      const Eigen::Vector2d a = P[i], b = P[i + 1];
      const double t = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      d = std::min(d, (q - (a + t * (b - a))).norm());
    }
    return z <= ground_(x) ? d : -d;
  }

  Polyline ground_;
  Circle c_;
  double xa_ = 0, xb_ = 0, w_ = 0;
};

/// \brief A concrete block (the house) standing on the ground.
struct HouseSpec {
  double gap_from_toe = 4.0;  ///< m from the toe to the house's slope-facing wall
  double length = 3.0;        ///< along x (m)
  double width = 4.0;         ///< along y (m), centred on the slope's width
  double height = 3.0;        ///< m
  double density = 2400.0;    ///< kg/m^3 (concrete)
};

/// \brief A slope section extruded over a width, with its slip circle, toe and house.
struct Slope3D {
  SlopeSection section;
  double width = 0;             ///< extrusion width (m), y in [0, width]
  Circle circle;                ///< slip circle bounding the sliding body
  double toe_x = 0;             ///< x of the toe
  std::optional<HouseSpec> house;
  double soil_density = 2000;   ///< kg/m^3

  /// The body above `circle` (entry/exit from Bishop's geometry routine).
  SlidingBody body() const {
    const BishopResult r = bishop_fs(section, circle);
    if (!r.valid) throw std::runtime_error("Slope3D: slip circle is not valid: " + r.reason);
    return SlidingBody(section.surface, circle, r.x_entry, r.x_exit, width);
  }
  /// Bishop FS of `circle`.
  double factor_of_safety() const { return bishop_fs(section, circle).fs; }
  /// House box (x, y, z ranges) or an empty box without a house.
  geometry::Aabb house_box() const {
    geometry::Aabb b;
    if (!house) return b;
    const double x0 = toe_x + house->gap_from_toe;
    const double z0 = section.surface(x0);
    b.extend(Eigen::Vector3d(x0, 0.5 * (width - house->width), z0));
    b.extend(Eigen::Vector3d(x0 + house->length, 0.5 * (width + house->width), z0 + house->height));
    return b;
  }
};

/// \brief Geometry parameters of the default paper slope (see docs/model.md).
struct PaperSlopeParams {
  double height = 11.35;        ///< H (m), toe at z = 0
  double angle_deg = 40.0;      ///< face inclination
  double crest_length = 22.7;   ///< crest plateau from x = 0 to the crest edge (m)
  double runout_length = 25.0;  ///< toe plateau beyond the toe (m)
  double base_depth = 11.35;    ///< firm base below the toe (m)
  double cohesion = 10e3;       ///< Pa
  double friction_deg = 21.3;
  double unit_weight = 20e3;    ///< N/m^3 (2000 kg/m^3 x 10 m/s^2 as in the paper's 20 kN/m3)
  double body_volume = 334.84;  ///< target sliding-body volume (m^3): sets the width
};

/// The section of the paper slope: crest plateau, 40 deg face, toe plateau, homogeneous soil.
inline SlopeSection paper_slope_section(const PaperSlopeParams& p = {}) {
  const double run = p.height / std::tan(p.angle_deg * kPi / 180.0);
  const double xc = p.crest_length, xt = xc + run;
  SlopeSection s;
  s.surface = Polyline::from_pairs({{0, p.height}, {xc, p.height}, {xt, 0}, {xt + p.runout_length, 0}}, "paper slope");
  s.layers.push_back({Polyline::horizontal(-p.base_depth, 0, xt + p.runout_length), p.cohesion, p.friction_deg,
                      p.unit_weight, "soil"});
  return s;
}

/// The paper's default 3D slope (the geometry of Yang et al. 2022 is not available; this one
/// is defined to match the paper's numbers): c = 10 kPa, phi = 21.3 deg, gamma = 20 kN/m3,
/// H = 11.35 m at 40 deg, Bishop critical circle stored below (FS 1.00, found by
/// `search_critical_circle`; tests/model re-run the search), width chosen so that the
/// sliding body is 334.84 m3, and a 3 x 4 x 3 m concrete house 4 m beyond the toe.
inline Slope3D default_paper_slope() {
  const PaperSlopeParams p;
  Slope3D s;
  s.section = paper_slope_section(p);
  s.toe_x = p.crest_length + p.height / std::tan(p.angle_deg * kPi / 180.0);
  s.circle = {36.2236, 16.8873, 16.8873};  // critical circle of the search (xc, yc, R), m
  s.width = 1.0;
  s.width = p.body_volume / s.body().area();
  s.house = HouseSpec{};
  s.soil_density = 2000;
  return s;
}

}  // namespace sphdem::model
