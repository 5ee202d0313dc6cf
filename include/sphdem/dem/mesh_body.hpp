#pragma once
/// \file
/// \brief A rigid body from a closed triangle mesh: mass, centre of mass and inertia from the
/// mesh (divergence theorem, sphdem::geometry), particles on a cubic lattice inside it.
#include <cmath>
#include <stdexcept>
#include <string>

#include "sphdem/dem/body.hpp"
#include "sphdem/geometry/mass_properties.hpp"
#include "sphdem/geometry/mesh.hpp"

namespace sphdem::dem {

/// \brief How the mesh is represented by particles.
enum class MeshFill { solid, surface };

/// Lattice points (spacing `spacing`, phase aligned to the bounding box) inside `mesh`; with
/// MeshFill::surface only those within one spacing of the surface. A mesh too small for a single
/// lattice point gets one particle at its centroid.
inline BodySpec mesh_body(const geometry::TriangleMesh& mesh, double density, double spacing,
                          MeshFill fill = MeshFill::solid, std::string name = "mesh") {
  if (!(spacing > 0)) throw std::invalid_argument("mesh_body '" + name + "': spacing must be > 0");
  const geometry::MassProperties mp = geometry::mass_properties(mesh, density);
  if (!(mp.volume > 0))
    throw std::invalid_argument("mesh_body '" + name + "': mesh volume is not positive (open mesh or inward winding?)");
  BodySpec b;
  b.name = std::move(name);
  const geometry::MeshInside inside(mesh);
  const auto box = inside.box();
  const Eigen::Vector3d ext = box.hi - box.lo;
  int n[3];
  Eigen::Vector3d start;
  for (int d = 0; d < 3; ++d) {
    n[d] = std::max(1, static_cast<int>(std::floor(ext[d] / spacing)));
    start[d] = box.lo[d] + 0.5 * (ext[d] - (n[d] - 1) * spacing);  // centred lattice
  }
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Eigen::Vector3d p = start + Eigen::Vector3d(i, j, k) * spacing;
        if (!inside(p)) continue;
        if (fill == MeshFill::surface && geometry::distance_to_surface(mesh, p) > spacing) continue;
        b.particles.push_back(p);
      }
  if (b.particles.empty()) b.particles.push_back(mp.centroid);
  b.particle_radius = 0.5 * spacing;
  b.particle_volume = spacing * spacing * spacing;
  b.mass = mp.mass;
  b.com = mp.centroid;
  b.inertia = mp.inertia;
  return b;
}

}  // namespace sphdem::dem
