#pragma once
/// \file
/// \brief What a solver holds in memory, counted exactly: capacity x element size of every
/// backend vector (host or device memory), field by field.
///
/// The soil solver is walked through its checkpoint (every field a step carries to the next,
/// so a field added there is counted here without change) plus its scratch: the cell grid,
/// the neighbour lists and the energy budget's work arrays. tests/cost checks the sum against
/// the heap bytes the solver really holds (Serial backend).
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace sphdem::analysis {

/// One array (or group of arrays) and its bytes.
struct StorageField {
  std::string name;
  std::size_t bytes = 0;
};

/// The arrays of one solver.
struct Storage {
  std::vector<StorageField> fields;
  std::size_t particles = 0;

  void add(std::string name, std::size_t bytes) { fields.push_back({std::move(name), bytes}); }
  std::size_t total() const {
    std::size_t t = 0;
    for (const auto& f : fields) t += f.bytes;
    return t;
  }
  /// Bytes of the field `name` (0 when the solver has no such field).
  std::size_t bytes(const std::string& name) const {
    for (const auto& f : fields)
      if (f.name == name) return f.bytes;
    return 0;
  }
  bool has(const std::string& name) const {
    for (const auto& f : fields)
      if (f.name == name) return true;
    return false;
  }
  double per_particle() const { return particles > 0 ? double(total()) / double(particles) : 0.0; }
};

/// capacity x element size of a backend vector (std::vector or thrust::device_vector).
template <class V>
std::size_t capacity_bytes(const V& v) {
  return static_cast<std::size_t>(v.capacity()) * sizeof(typename V::value_type);
}

namespace detail {
/// A saving archive (io/checkpoint.hpp's interface) that records the bytes of each vector.
struct ByteCounter {
  static constexpr bool saving = true;
  static constexpr bool counts_scratch = true;  ///< also the arrays a checkpoint leaves out
  Storage* out = nullptr;
  template <class T>
  void value(const std::string&, T&) {}
  template <class Exec, class V>
  void vec(const std::string& name, V& v, bool = false) {
    out->add(name, capacity_bytes(v));
  }
};
}  // namespace detail

/// Every array of a soil::SoilSolver, by name ("soil.x", ..., "soil.kappa" only where the model
/// carries plastic strain, "soil.grid", "soil.neighbors", "soil.energy_work").
template <class Soil>
Storage soil_storage(const Soil& s) {
  Storage st;
  st.particles = static_cast<std::size_t>(s.size());
  detail::ByteCounter ar{&st};
  // A saving archive only reads: checkpoint()'s restore branch is compiled out.
  const_cast<Soil&>(s).checkpoint(ar, "soil");
  st.add("soil.grid", s.grid().bytes());
  st.add("soil.neighbors", s.neighbor_list().bytes());
  st.add("soil.energy_work", s.energy_budget().bytes());
  return st;
}

}  // namespace sphdem::analysis
