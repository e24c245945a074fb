#pragma once
// Snapshots of all velocities and angular velocities at a given tau, in a small binary format
// (docs/sim.md, "Snapshot format"). All numbers little-endian (the format is only written on such machines):
//
//   offset  size  field
//        0     8  magic "RCSNAP01"
//        8     4  uint32 format version (2; version 1 files, without provenance, are still read)
//       12     4  uint32 header size H in bytes: 96 + M rounded up to a multiple of 8 (96 in version 1)
//       16     8  uint64 N
//       24     8  double tau
//       32     8  double scale S: stored values are S times the physical ones (units sqrt(T_tr(0)), a = m = 1)
//       40     8  double T_tr   (physical, units of T_tr(0))
//       48     8  double T_rot  (physical)
//       56     8  double q = 4 I / (m a^2)
//       64     8  uint64 seed
//       72     8  uint64 stream id (replica)
//       80     8  uint64 collisions since the switch
//       88     4  uint32 CRC-32 (Boost.CRC crc_32_type) of the whole file with this field zeroed
//       92     4  uint32 M, bytes of provenance text (0 in version 1)
//       96     M  provenance: UTF-8 lines "key: value\n" (program, version, model, method, every parameter)
//   96 + M        zero padding up to H
//        H  24 N  double v[N][3]
//  H + 24N  24 N  double w[N][3]
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "roughcool/theory/collision.hpp"  // Material, Cohesion
#include "roughcool/theory/provenance.hpp"

namespace roughcool::sim {

struct Snapshot {
  std::uint64_t N = 0;
  double tau = 0, scale = 1, T_tr = 0, T_rot = 0, q = 0.4;
  std::uint64_t seed = 0, stream = 0, collisions = 0;
  std::vector<double> v, w;  ///< 3N each, engine (scaled) units
  std::string provenance;    ///< "key: value" lines: program, version, model, method, parameters
  /// Positions (event-driven snapshots in HDF5, snapshot_hdf5.hpp): 3N values in [0, box_length), units of the
  /// diameter; empty when the snapshot has none (DSMC, and every binary snapshot).
  std::vector<double> r;
  std::vector<std::uint64_t> id;  ///< particle number of each row; empty: rows are particles 0..N-1
  double box_length = 0;          ///< side L of the periodic box; 0 without positions
  double phi = 0;                 ///< packing fraction N (pi/6) a^3 / L^3; 0 without positions

  /// Physical velocity component (units sqrt(T_tr(0))) of particle i, dimension d.
  double v_phys(std::size_t i, int d) const { return v[3 * i + static_cast<std::size_t>(d)] / scale; }
  double w_phys(std::size_t i, int d) const { return w[3 * i + static_cast<std::size_t>(d)] / scale; }
};

/// Writes through a temporary file and rename(2). Throws InputError if the file cannot be written.
void write_snapshot(const std::string& path, const Snapshot& s);
/// Reads a snapshot of either format: an HDF5 file (snapshot_hdf5.hpp) or the binary format above, whose magic,
/// version, size and checksum it verifies. Throws InputError on any mismatch.
Snapshot read_snapshot(const std::string& path);

/// The start of a snapshot's provenance: program, version, command, model, method, the material and the cohesion
/// (eps, mu, beta0, beta_min, q, cohesion_kappa); the engine adds its own parameters, seed and stream, and stores
/// `lines()` in Snapshot::provenance.
Provenance snapshot_provenance(std::string_view command, const std::string& model, const std::string& method,
                               const Material& m, const Cohesion& c);

namespace detail {
std::uint32_t crc32(const void* data, std::size_t n);
/// InputError (one line naming the file, the field and the row) for contents no run writes behind an intact frame:
/// a non-finite number, a position outside [0, box_length), an id given to two rows.
void check_snapshot_contents(const Snapshot& s, const std::string& path);
/// Whole file; InputError naming `what` if it cannot be read.
std::string read_file(const std::string& path, const std::string& what);
}  // namespace detail

}  // namespace roughcool::sim
