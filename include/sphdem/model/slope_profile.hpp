#pragma once
/// \file
/// \brief 2D slope cross-sections: a ground profile, soil layers (top first, each with a bottom
/// polyline and strength), pore water (r_u or a piezometric line). Pure C++/Eigen.
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphdem::model {

inline constexpr double kPi = 3.14159265358979323846;

/// \brief Piecewise-linear y(x) with x strictly increasing; constant beyond its ends.
class Polyline {
 public:
  Polyline() = default;
  explicit Polyline(std::vector<Eigen::Vector2d> pts, const std::string& what = "polyline") : pts_(std::move(pts)) {
    if (pts_.size() < 2) throw std::invalid_argument(what + ": needs at least 2 points");
    for (std::size_t i = 1; i < pts_.size(); ++i)
      if (!(pts_[i].x() > pts_[i - 1].x()))
        throw std::invalid_argument(what + ": x must increase strictly (point " + std::to_string(i) + ")");
  }
  static Polyline from_pairs(const std::vector<std::array<double, 2>>& p, const std::string& what = "polyline") {
    std::vector<Eigen::Vector2d> v;
    for (const auto& a : p) v.emplace_back(a[0], a[1]);
    return Polyline(std::move(v), what);
  }
  /// Horizontal line y = c over [x0, x1].
  static Polyline horizontal(double y, double x0, double x1) {
    return Polyline({Eigen::Vector2d(x0, y), Eigen::Vector2d(x1, y)});
  }
  double operator()(double x) const {
    if (x <= pts_.front().x()) return pts_.front().y();
    if (x >= pts_.back().x()) return pts_.back().y();
    const auto it = std::upper_bound(pts_.begin(), pts_.end(), x,
                                     [](double v, const Eigen::Vector2d& p) { return v < p.x(); });
    const Eigen::Vector2d& b = *it;
    const Eigen::Vector2d& a = *(it - 1);
    return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
  }
  double x_min() const { return pts_.front().x(); }
  double x_max() const { return pts_.back().x(); }
  double y_min() const {
    double y = pts_.front().y();
    for (const auto& p : pts_) y = std::min(y, p.y());
    return y;
  }
  double y_max() const {
    double y = pts_.front().y();
    for (const auto& p : pts_) y = std::max(y, p.y());
    return y;
  }
  const std::vector<Eigen::Vector2d>& points() const { return pts_; }
  bool empty() const { return pts_.empty(); }

 private:
  std::vector<Eigen::Vector2d> pts_;
};

/// \brief One soil layer: material between the layer above (or the ground) and `bottom`.
struct SoilLayer {
  Polyline bottom;
  double cohesion = 0;      ///< Pa (effective c')
  double friction_deg = 0;  ///< effective phi', degrees
  double unit_weight = 0;   ///< N/m^3 (total)
  std::string name;
};

/// \brief A 2D slope cross-section. The last layer's bottom is the firm base no slip circle
/// may cut.
struct SlopeSection {
  Polyline surface;                     ///< ground profile, x increasing
  std::vector<SoilLayer> layers;        ///< top layer first
  double ru = 0;                        ///< pore-pressure ratio u / (gamma h)
  std::optional<Polyline> piezometric;  ///< phreatic/piezometric line (pressure head above the base)
  double unit_weight_water = 9.81e3;    ///< N/m^3

  const Polyline& firm_base() const { return layers.back().bottom; }

  /// Checks the inputs; `where` names the source in errors (e.g. the scene).
  void validate(const std::string& where = "slope") const {
    if (surface.empty()) throw std::invalid_argument(where + ": slope.surface is missing");
    if (layers.empty()) throw std::invalid_argument(where + ": at least one slope.layer is required");
    for (std::size_t k = 0; k < layers.size(); ++k) {
      const auto& l = layers[k];
      const std::string id = where + ": slope.layer[" + std::to_string(k) + "]";
      if (l.bottom.empty()) throw std::invalid_argument(id + ".bottom is missing");
      if (l.cohesion < 0) throw std::invalid_argument(id + ".cohesion must be >= 0");
      if (l.friction_deg < 0 || l.friction_deg >= 90) throw std::invalid_argument(id + ".friction_deg must be in [0, 90)");
      if (!(l.unit_weight > 0)) throw std::invalid_argument(id + ".unit_weight must be > 0");
    }
    if (ru < 0 || ru >= 1) throw std::invalid_argument(where + ": water.ru must be in [0, 1)");
    if (ru > 0 && piezometric) throw std::invalid_argument(where + ": give water.ru or water.piezometric, not both");
    // The firm base must lie below the ground everywhere on the profile.
    for (const auto& p : surface.points())
      if (firm_base()(p.x()) > p.y())
        throw std::invalid_argument(where + ": the last layer's bottom (firm base) is above the ground at x = " +
                                    std::to_string(p.x()));
  }

  /// Index of the layer that holds point (x, y) below the ground (-1 above the ground or
  /// below the firm base). A layer reaches from the bottom of the one above (or the ground)
  /// down to its own bottom.
  int layer_at(double x, double y) const {
    if (y > surface(x)) return -1;
    for (std::size_t k = 0; k < layers.size(); ++k)
      if (y >= layers[k].bottom(x)) return static_cast<int>(k);
    return -1;
  }
};

}  // namespace sphdem::model
