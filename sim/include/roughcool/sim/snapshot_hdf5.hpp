#pragma once
// Snapshots in HDF5 (docs/snapshots.md): what the run protocol writes. One file per snapshot, readable by any HDF5
// tool (h5py, h5dump):
//
//   user block          512 bytes: magic "RCSNAPH5", version, CRC-32 and size of the file (HDF5 readers skip it)
//   /                   attributes: format = "roughcool snapshot", format_version = 3, N, tau, T_tr, T_rot, q,
//                       engine_scale, seed, stream, collisions, provenance (the "key: value" text);
//                       with positions also box_length and phi
//   /velocity           float64 [N][3], physical units sqrt(T_tr(0)/m)
//   /angular_velocity   float64 [N][3], physical units sqrt(T_tr(0)/m)/a
//   /position           float64 [N][3] in [0, box_length), units a (event-driven snapshots only)
//   /id                 uint64 [N], the particle number of each row
//   /provenance         a group whose attributes are the provenance fields (numbers as numbers)
//
// The file is built in memory and written through a temporary name and rename(2), so a reader never sees half of
// it. The binary format of snapshot.hpp is still read (read_snapshot() reads both).
#include <string>
#include <string_view>

#include "roughcool/sim/snapshot.hpp"

namespace roughcool::sim {

/// Version of the HDF5 layout (1 and 2 are the binary formats of snapshot.hpp).
inline constexpr unsigned hdf5_snapshot_version = 3;

/// Writes `s` (velocities in engine units, divided by s.scale on the way) atomically. A snapshot with positions
/// needs 3N of them and box_length > 0. Throws InputError if the file cannot be written.
void write_snapshot_hdf5(const std::string& path, const Snapshot& s);

/// Reads an HDF5 snapshot. The returned velocities are physical (scale = 1). InputError naming the file if it is
/// not an HDF5 file, not a roughcool snapshot, truncated, corrupt (checksum) or of an unknown version.
Snapshot read_snapshot_hdf5(const std::string& path);

namespace detail {
/// True if `bytes` starts with the magic of the user block of an HDF5 snapshot ("RCSNAPH5").
bool is_hdf5_snapshot(std::string_view bytes);
/// Reads the HDF5 snapshot held in `bytes` (the content of the file `path`, named in messages); its size and checksum
/// are checked before the HDF5 library reads it.
Snapshot read_snapshot_hdf5_image(const std::string& path, const std::string& bytes);
}  // namespace detail

}  // namespace roughcool::sim
