#pragma once
/// \file
/// \brief Volume, centroid and inertia tensor of a closed triangle mesh (divergence theorem),
/// volume-equivalent sphere scaling and uniform random rotations. Pure C++/Eigen (no VTK).
#include "sphdem/geometry/mesh.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

namespace sphdem::geometry {

/// \brief Rigid-body properties of a homogeneous solid bounded by a closed mesh.
struct MassProperties {
  double volume = 0;                                       ///< m^3 (positive for outward winding)
  double mass = 0;                                         ///< density * volume
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();      ///< centre of mass
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       ///< about the centroid, world axes (kg m^2)
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();  ///< ascending eigenvalues of inertia
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity(); ///< columns: eigenvectors (right-handed)
  double equivalent_diameter = 0;                          ///< diameter of the sphere of equal volume
};

/// Diameter of the sphere of volume v: d = (6 v / pi)^(1/3).
inline double equivalent_sphere_diameter(double volume) {
  return std::cbrt(6.0 * volume / 3.14159265358979323846);
}
inline double sphere_volume(double diameter) {
  return 3.14159265358979323846 / 6.0 * diameter * diameter * diameter;
}

/// Mass properties by summing the signed tetrahedra (o, a, b, c) of every triangle:
/// for a tetrahedron with one vertex at the origin, integral of x x^T dV =
/// V/20 (sum_i v_i v_i^T + s s^T), s = a + b + c. The reference point o is the vertex mean,
/// which keeps the sums well conditioned for meshes far from the origin.
inline MassProperties mass_properties(const TriangleMesh& m, double density = 1.0) {
  if (m.triangles.empty()) throw std::invalid_argument("mass_properties: mesh has no triangles");
  if (!(density > 0)) throw std::invalid_argument("mass_properties: density must be > 0");
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const auto& v : m.vertices) o += v;
  o /= static_cast<double>(m.vertices.size());
  double vol = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T dV about o
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]] - o, b = m.vertices[t[1]] - o, c = m.vertices[t[2]] - o;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d s = a + b + c;
    vol += v;
    first += v * s / 4.0;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(vol > 0))
    throw std::invalid_argument("mass_properties: signed volume " + std::to_string(vol) +
                                " is not positive (open mesh or inward normals; run orient_outward)");
  MassProperties p;
  p.volume = vol;
  p.mass = density * vol;
  const Eigen::Vector3d c_rel = first / vol;
  p.centroid = o + c_rel;
  const Eigen::Matrix3d cov = density * (second - vol * c_rel * c_rel.transpose());
  p.inertia = cov.trace() * Eigen::Matrix3d::Identity() - cov;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(p.inertia);
  p.principal_moments = es.eigenvalues();
  p.principal_axes = es.eigenvectors();
  if (p.principal_axes.determinant() < 0) p.principal_axes.col(2) *= -1.0;
  p.equivalent_diameter = equivalent_sphere_diameter(vol);
  return p;
}

/// Moves the mesh so that its centroid is at the origin; returns the old centroid.
inline Eigen::Vector3d recentre(TriangleMesh& m) {
  const Eigen::Vector3d c = mass_properties(m).centroid;
  translate(m, -c);
  return c;
}

/// Scales a mesh (about its centroid, which stays put) so that its volume-equivalent sphere
/// diameter becomes `diameter`; returns the factor applied.
inline double scale_to_equivalent_diameter(TriangleMesh& m, double diameter) {
  if (!(diameter > 0)) throw std::invalid_argument("scale_to_equivalent_diameter: diameter must be > 0");
  const MassProperties p = mass_properties(m);
  const double f = diameter / p.equivalent_diameter;
  for (auto& v : m.vertices) v = p.centroid + f * (v - p.centroid);
  return f;
}

/// Uniform double in [0, 1) from 53 random bits: the same on every standard library,
/// unlike std::uniform_real_distribution, so a seed gives the same model everywhere.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

/// Rotation drawn uniformly on SO(3) (Haar measure): a unit quaternion from three uniforms
/// (Shoemake, Graphics Gems III, 1992).
inline Eigen::Quaterniond random_rotation(std::mt19937_64& rng) {
  const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
  const double two_pi = 2.0 * 3.14159265358979323846;
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(two_pi * u3), a * std::sin(two_pi * u2),
                            a * std::cos(two_pi * u2), b * std::sin(two_pi * u3));
}

}  // namespace sphdem::geometry
