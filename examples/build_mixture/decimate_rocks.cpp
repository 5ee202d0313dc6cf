// Builds the project's own rock library (data/rocks/) from the original scans:
// read (STL.xz/PLY), convert to metres, weld/check/orient, recentre, VTK quadric decimation,
// check the volume change (< 1 %), write binary STL and library.csv.
// Usage: decimate_rocks SOURCE_DIR OUT_DIR [TARGET_TRIANGLES=2000]
#include "sphdem/geometry/mesh_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;
using namespace sphdem::geometry;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: decimate_rocks SOURCE_DIR OUT_DIR [TARGET_TRIANGLES]\n";
    return 2;
  }
  const fs::path src = argv[1], out = argv[2];
  const int target = argc > 3 ? std::atoi(argv[3]) : 2000;
  fs::create_directories(out);
  // Units per SOURCES.md of the scans: two IBOIS stones are in millimetres.
  const std::map<std::string, double> unit_scale = {{"ibois_low_res_E34.ply", 1e-3},
                                                    {"ibois_remeshed_high_res_A0.ply", 1e-3}};
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(src)) {
    const std::string n = e.path().filename().string();
    if (n.size() > 7 && (n.rfind(".stl.xz") == n.size() - 7 || n.rfind(".ply") == n.size() - 4)) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::ofstream csv(out / "library.csv");
  csv << "file,source,triangles_original,triangles,volume_original_m3,volume_m3,volume_change,"
         "equivalent_diameter_m,extent_x_m,extent_y_m,extent_z_m,method,self_intersection\n";
  int bad = 0;
  try {
    for (const auto& f : files) {
      const std::string name = f.filename().string();
      MeshReadOptions opt;
      opt.unit_scale = unit_scale.count(name) ? unit_scale.at(name) : 1.0;
      opt.recentre = true;
      opt.outer_shell_only = true;  // scan cavities/fragments are artefacts
      opt.max_extent = 5.0;  // these are hand-sized stones
      MeshReport r0 = read_mesh_report(f, opt);
      const MassProperties p0 = mass_properties(r0.mesh);
      std::string method;
      TriangleMesh dec = decimate(r0.mesh, target, &method);
      const MeshReport r1 = prepare_solid(dec, name + " (decimated)");
      TriangleMesh m1 = r1.mesh;
      recentre(m1);
      const MassProperties p1 = mass_properties(m1);
      const double change = (p1.volume - p0.volume) / p0.volume;
      std::string stem = name.substr(0, name.find('.'));
      const fs::path dst = out / (stem + ".stl");
      write_stl(dst.string(), m1, "sphdem rock " + stem + " metres, recentred");
      // Read back what was written (float storage) for the record.
      const MeshReport back = prepare_solid(read_stl_soup(dst.string()), dst.string());
      const double change_file = (back.volume - p0.volume) / p0.volume;
      const Eigen::Vector3d ext = bounding_box(m1).extent();
      csv << stem + ".stl," << name << "," << r0.mesh.triangles.size() << "," << back.mesh.triangles.size() << ","
          << p0.volume << "," << back.volume << "," << change_file << "," << p1.equivalent_diameter << "," << ext.x()
          << "," << ext.y() << "," << ext.z() << "," << method << ",\n";  // strict: nothing accepted
      std::printf("%-34s %6zu -> %5zu tris  V %.6e m3  change %+.4f %%  %s%s\n", name.c_str(),
                  r0.mesh.triangles.size(), back.mesh.triangles.size(), p0.volume, 100 * change_file, method.c_str(),
                  std::abs(change) < 0.01 ? "" : "  <-- over 1 %");
      for (const auto& n : r0.notes) std::printf("    note: %s\n", n.c_str());
      if (std::abs(change_file) >= 0.01) ++bad;
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return bad == 0 ? 0 : 1;
}
