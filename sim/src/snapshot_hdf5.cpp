#include "roughcool/sim/snapshot_hdf5.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/output_file.hpp"

namespace roughcool::sim {

namespace {

constexpr const char* format_name = "roughcool snapshot";

// The file starts with an HDF5 user block (which every HDF5 reader skips) that frames the HDF5 file after it:
//   0  8  magic "RCSNAPH5"
//   8  4  uint32 format version (hdf5_snapshot_version)
//  12  4  uint32 CRC-32 (Boost.CRC crc_32_type) of the bytes from checked_from (24) to the end
//  16  8  uint64 size of the whole file
//  24     a line of text saying what the file is, then zeros up to user_block_size
// The checksum is verified before the HDF5 library sees a byte: the library is not hardened against damaged files
// (a flipped bit in its metadata can crash or hang it), so damage is caught here.
constexpr char frame_magic[8] = {'R', 'C', 'S', 'N', 'A', 'P', 'H', '5'};
constexpr std::size_t user_block_size = 512, checked_from = 24;
constexpr char hdf5_signature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};  // the HDF5 file's first bytes
constexpr std::string_view frame_text = "roughcool snapshot: an HDF5 file after this 512-byte user block\n";

// The HDF5 library keeps global state; replicas write their snapshots from several threads, and a build of the
// library need not be thread-safe, so every use goes through this lock.
std::mutex& hdf5_lock() {
  static std::mutex m;
  return m;
}

// Raised inside this file when an HDF5 call fails; turned into the InputError of the caller.
struct Hdf5Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

hid_t checked(hid_t id, const char* what) {
  if (id < 0) throw Hdf5Failure(what);
  return id;
}
void checked(herr_t rc, const char* what, int) {
  if (rc < 0) throw Hdf5Failure(what);
}

// One HDF5 identifier, closed with its own close function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const char* what) : id_(checked(id, what)), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

Handle utf8_string_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  checked(H5Tset_size(t, H5T_VARIABLE), "string size", 0);
  checked(H5Tset_cset(t, H5T_CSET_UTF8), "string encoding", 0);
  return t;
}

void put_attribute(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, const void* value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "attribute space");
  Handle a(H5Acreate2(loc, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
  checked(H5Awrite(a, mem_type, value), name, 0);
}
void put_double(hid_t loc, const char* name, double x) {
  put_attribute(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &x);
}
void put_u64(hid_t loc, const char* name, std::uint64_t x) {
  put_attribute(loc, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &x);
}
void put_i64(hid_t loc, const char* name, std::int64_t x) {
  put_attribute(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &x);
}
void put_string(hid_t loc, const char* name, const std::string& text) {
  const Handle t = utf8_string_type();
  const char* p = text.c_str();
  put_attribute(loc, name, t, t, &p);
}

void put_array(hid_t file, const char* name, const std::vector<double>& x, std::size_t N) {
  const hsize_t dims[2] = {N, 3};
  Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose, name);
  Handle d(H5Dcreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose, name);
  checked(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data()), name, 0);
}

// The provenance fields as attributes of the group /provenance: a value that reads as a JSON number or bool is
// stored as a number, anything else as its text (the whole text is also the root attribute "provenance").
void put_provenance_fields(hid_t file, const std::string& text) {
  Handle g(H5Gcreate2(file, "provenance", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "provenance group");
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos || colon == 0) continue;
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    if (H5Aexists(g, key.c_str()) > 0) continue;  // the first of repeated keys
    const auto j = nlohmann::json::parse(value, nullptr, false);
    if (j.is_number_unsigned()) put_u64(g, key.c_str(), j.get<std::uint64_t>());
    else if (j.is_number_integer()) put_i64(g, key.c_str(), j.get<std::int64_t>());
    else if (j.is_number_float()) put_double(g, key.c_str(), j.get<double>());
    else put_string(g, key.c_str(), value);
  }
}

std::string build_image(const Snapshot& s) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access list");
  checked(H5Pset_fapl_core(fapl, 1 << 20, 0), "in-memory file", 0);  // built in memory, written atomically after
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "file creation list");
  checked(H5Pset_userblock(fcpl, user_block_size), "user block", 0);
  Handle file(H5Fcreate("snapshot.h5", H5F_ACC_TRUNC, fcpl, fapl), H5Fclose, "file");
  put_string(file, "format", format_name);
  put_u64(file, "format_version", hdf5_snapshot_version);
  put_u64(file, "N", s.N);
  put_double(file, "tau", s.tau);
  put_double(file, "T_tr", s.T_tr);
  put_double(file, "T_rot", s.T_rot);
  put_double(file, "q", s.q);
  put_double(file, "engine_scale", s.scale);
  put_u64(file, "seed", s.seed);
  put_u64(file, "stream", s.stream);
  put_u64(file, "collisions", s.collisions);
  put_string(file, "provenance", s.provenance);
  // Physical values in the file: a reader needs no scale.
  Snapshot stored = s;
  stored.scale = 1.0;
  for (std::size_t k = 0; k < s.v.size(); ++k) {
    stored.v[k] = s.v[k] / s.scale;
    stored.w[k] = s.w[k] / s.scale;
  }
  if (stored.id.empty())
    for (std::uint64_t k = 0; k < s.N; ++k) stored.id.push_back(k);
  if (stored.r.empty()) stored.box_length = stored.phi = 0.0;
  put_array(file, "velocity", stored.v, s.N);
  put_array(file, "angular_velocity", stored.w, s.N);
  if (!s.r.empty()) {
    put_double(file, "box_length", s.box_length);
    put_double(file, "phi", s.phi);
    put_array(file, "position", s.r, s.N);
  }
  {
    const hsize_t dims[1] = {s.N};
    Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose, "id");
    Handle d(H5Dcreate2(file, "id", H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose, "id");
    checked(H5Dwrite(d, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, stored.id.data()), "id", 0);
  }
  put_provenance_fields(file, s.provenance);
  checked(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush", 0);
  const ssize_t n = H5Fget_file_image(file, nullptr, 0);
  if (n <= 0) throw Hdf5Failure("file image");
  std::string image(static_cast<std::size_t>(n), '\0');
  if (H5Fget_file_image(file, image.data(), image.size()) != n) throw Hdf5Failure("file image");
  // The image may or may not hold the user block: if it begins with the HDF5 signature, it does not.
  if (image.size() >= 8 && std::memcmp(image.data(), hdf5_signature, 8) == 0)
    image.insert(0, user_block_size, '\0');
  if (image.size() <= user_block_size || std::memcmp(image.data() + user_block_size, hdf5_signature, 8) != 0)
    throw Hdf5Failure("file image");
  std::memcpy(image.data(), frame_magic, 8);
  std::memcpy(image.data() + checked_from, frame_text.data(), frame_text.size());
  const std::uint32_t version = hdf5_snapshot_version;
  const std::uint32_t crc = detail::crc32(image.data() + checked_from, image.size() - checked_from);
  const std::uint64_t size = image.size();
  std::memcpy(image.data() + 8, &version, 4);
  std::memcpy(image.data() + 12, &crc, 4);
  std::memcpy(image.data() + 16, &size, 8);
  return image;
}

bool has_attribute(hid_t loc, const char* name) { return H5Aexists(loc, name) > 0; }

// The bytes the file holds for an attribute must be those its type and shape need: the library copies the type's
// size times the count out of a buffer of the stored size without comparing the two.
void check_stored_size(hid_t a, const char* name, hsize_t needed) {
  if (H5Aget_storage_size(a) != needed) throw Hdf5Failure(name);
}

template <class T>
T get_number(hid_t loc, const char* name, hid_t mem_type) {
  if (!has_attribute(loc, name)) throw Hdf5Failure(name);
  Handle a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, name);
  Handle space(H5Aget_space(a), H5Sclose, name);
  Handle t(H5Aget_type(a), H5Tclose, name);
  const H5T_class_t c = H5Tget_class(t);
  if (H5Sget_simple_extent_npoints(space) != 1 || (c != H5T_INTEGER && c != H5T_FLOAT)) throw Hdf5Failure(name);
  const std::size_t size = H5Tget_size(t);  // 16 bytes at most: a number of any wider type is not ours
  if (size == 0 || size > 16) throw Hdf5Failure(name);
  check_stored_size(a, name, size);
  T x{};
  checked(H5Aread(a, mem_type, &x), name, 0);
  return x;
}
double get_double(hid_t loc, const char* name) { return get_number<double>(loc, name, H5T_NATIVE_DOUBLE); }
std::uint64_t get_u64(hid_t loc, const char* name) { return get_number<std::uint64_t>(loc, name, H5T_NATIVE_UINT64); }

std::string get_string(hid_t loc, const char* name) {
  if (!has_attribute(loc, name)) throw Hdf5Failure(name);
  Handle a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, name);
  Handle space(H5Aget_space(a), H5Sclose, name);
  Handle t(H5Aget_type(a), H5Tclose, name);
  if (H5Tget_class(t) != H5T_STRING || H5Tis_variable_str(t) <= 0 || H5Sget_simple_extent_npoints(space) != 1)
    throw Hdf5Failure(name);
  // A variable-length string is stored as its length (4 bytes), the address of its global heap collection (8, as
  // untrusted_hdf5 requires) and its index there (4).
  check_stored_size(a, name, 16);
  const Handle mem = utf8_string_type();
  char* p = nullptr;
  checked(H5Aread(a, mem, &p), name, 0);
  std::string text = p ? p : "";
  H5free_memory(p);
  return text;
}

// A dataset of exactly N rows of `cols` values (cols = 0: one dimension).
template <class T>
std::vector<T> get_array(hid_t file, const char* name, std::uint64_t N, int cols, hid_t mem_type) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) throw Hdf5Failure(name);
  Handle d(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose, name);
  Handle space(H5Dget_space(d), H5Sclose, name);
  const int rank = H5Sget_simple_extent_ndims(space);
  hsize_t dims[2] = {0, 0};
  if (rank != (cols == 0 ? 1 : 2) || H5Sget_simple_extent_dims(space, dims, nullptr) != rank || dims[0] != N ||
      (cols > 0 && dims[1] != static_cast<hsize_t>(cols)))
    throw Hdf5Failure(name);
  std::vector<T> x(static_cast<std::size_t>(N) * static_cast<std::size_t>(cols == 0 ? 1 : cols));
  checked(H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data()), name, 0);
  return x;
}

Snapshot parse_image(const std::string& path, const std::string& bytes) {
  const auto bad = [&](const std::string& why) { return InputError(fmt::format("snapshot '{}' is {}", path, why)); };
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access list");
  checked(H5Pset_fapl_core(fapl, 1 << 20, 0), "in-memory file", 0);
  checked(H5Pset_file_image(fapl, const_cast<char*>(bytes.data()), bytes.size()), "file image", 0);
  const hid_t opened = H5Fopen("snapshot.h5", H5F_ACC_RDONLY, fapl);
  if (opened < 0) throw bad("truncated or corrupt (the HDF5 library cannot open it)");
  Handle file(opened, H5Fclose, "file");
  if (!has_attribute(file, "format") || get_string(file, "format") != format_name)
    throw bad("not a roughcool snapshot (an HDF5 file without the attribute format = \"roughcool snapshot\")");
  const std::uint64_t version = get_u64(file, "format_version");
  if (version != hdf5_snapshot_version) throw bad(fmt::format("of an unknown format version ({})", version));
  Snapshot s;
  s.N = get_u64(file, "N");
  // 56 bytes per particle at least (v, w, id): a count the file cannot hold is refused before anything is allocated.
  if (s.N == 0 || s.N > bytes.size() / 56) throw bad("truncated or corrupt (particle count)");
  s.tau = get_double(file, "tau");
  s.T_tr = get_double(file, "T_tr");
  s.T_rot = get_double(file, "T_rot");
  s.q = get_double(file, "q");
  s.seed = get_u64(file, "seed");
  s.stream = get_u64(file, "stream");
  s.collisions = get_u64(file, "collisions");
  s.provenance = get_string(file, "provenance");
  s.scale = 1.0;
  s.v = get_array<double>(file, "velocity", s.N, 3, H5T_NATIVE_DOUBLE);
  s.w = get_array<double>(file, "angular_velocity", s.N, 3, H5T_NATIVE_DOUBLE);
  s.id = get_array<std::uint64_t>(file, "id", s.N, 0, H5T_NATIVE_UINT64);
  if (H5Lexists(file, "position", H5P_DEFAULT) > 0) {
    s.r = get_array<double>(file, "position", s.N, 3, H5T_NATIVE_DOUBLE);
    s.box_length = get_double(file, "box_length");
    s.phi = get_double(file, "phi");
    if (!(s.box_length > 0.0) || !std::isfinite(s.box_length)) throw bad("corrupt (box_length)");
  }
  detail::check_snapshot_contents(s, path);
  return s;
}

// What the HDF5 library would be given that it cannot be trusted with (the library of Debian 12, 1.10, is not
// hardened against crafted files whose frame checksum was made to match), or nullptr. `image` is the HDF5 file
// after the user block:
//  * the superblock must be where roughcool writes it (right after the user block), with 8-byte offsets and lengths;
//  * every global heap collection (where the variable-length strings live) must lead from one object to the next
//    within itself: a free-space object of size 0 makes the library loop forever, one that runs past its collection
//    makes it read beyond it. A collection is "GCOL", version 1, 3 reserved bytes, its size (8 bytes), then
//    objects: index (2 bytes), reference count (2), 4 reserved, size (8), the data padded to 8 bytes; index 0 is the
//    free space, whose size counts its header. A collection that runs past the end of the file is refused too (the
//    in-memory driver reads zeros there, a free-space object of size 0).
const char* untrusted_hdf5(std::string_view image) {
  if (image.size() < 16 || std::memcmp(image.data(), hdf5_signature, 8) != 0) return "superblock";
  const unsigned version = static_cast<unsigned char>(image[8]);
  const std::size_t sizes_at = version <= 1 ? 13 : 9;  // sizes of offsets and of lengths
  if (version > 3 || image[sizes_at] != 8 || image[sizes_at + 1] != 8) return "superblock";
  constexpr std::string_view collection("GCOL\1", 5);
  constexpr std::uint64_t header = 16, object_header = 16;
  for (std::size_t at = image.find(collection); at != std::string_view::npos; at = image.find(collection, at + 1)) {
    if (image.size() - at < header) return "global heap";
    std::uint64_t size = 0;
    std::memcpy(&size, image.data() + at + 8, 8);
    if (size > image.size() - at) return "global heap";
    for (std::uint64_t p = header; p + object_header <= size;) {
      std::uint16_t index = 0;
      std::uint64_t object_size = 0;
      std::memcpy(&index, image.data() + at + p, 2);
      std::memcpy(&object_size, image.data() + at + p + 8, 8);
      const std::uint64_t room = size - p;  // at least object_header
      if (index == 0) {
        if (object_size < object_header || object_size > room) return "global heap";
        p += object_size;
      } else {
        if (object_size > room - object_header || (object_size + 7) / 8 * 8 > room - object_header) return "global heap";
        p += object_header + (object_size + 7) / 8 * 8;
      }
    }
  }
  return nullptr;
}

}  // namespace

namespace detail {

bool is_hdf5_snapshot(std::string_view bytes) {
  return bytes.size() >= 8 && std::memcmp(bytes.data(), frame_magic, 8) == 0;
}

Snapshot read_snapshot_hdf5_image(const std::string& path, const std::string& bytes) {
  const auto bad = [&](const std::string& why) { return InputError(fmt::format("snapshot '{}' is {}", path, why)); };
  if (!is_hdf5_snapshot(bytes)) throw bad("not a roughcool snapshot");
  if (bytes.size() < checked_from) throw bad("truncated");
  std::uint32_t version = 0, crc = 0;
  std::uint64_t size = 0;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&crc, bytes.data() + 12, 4);
  std::memcpy(&size, bytes.data() + 16, 8);
  if (version != hdf5_snapshot_version) throw bad(fmt::format("of an unknown format version ({})", version));
  if (size != bytes.size() || size <= user_block_size)
    throw bad(fmt::format("truncated or corrupt ({} bytes, its header says {})", bytes.size(), size));
  if (detail::crc32(bytes.data() + checked_from, bytes.size() - checked_from) != crc)
    throw bad("corrupt (checksum mismatch)");
  if (const char* what = untrusted_hdf5(std::string_view(bytes).substr(user_block_size)))
    throw bad(fmt::format("corrupt (the {} of its HDF5 file)", what));
  const std::lock_guard<std::mutex> lock(hdf5_lock());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // failures become one message of ours, not an HDF5 error trace
  try {
    return parse_image(path, bytes);
  } catch (const Hdf5Failure& e) {
    throw InputError(fmt::format("snapshot '{}' is corrupt (cannot read '{}')", path, e.what()));
  }
}

}  // namespace detail

void write_snapshot_hdf5(const std::string& path, const Snapshot& s) {
  if (s.N == 0 || s.v.size() != 3 * s.N || s.w.size() != 3 * s.N || !(s.r.empty() || s.r.size() == 3 * s.N) ||
      !(s.id.empty() || s.id.size() == s.N))
    throw std::invalid_argument("write_snapshot_hdf5: array sizes != 3N (N for ids)");
  if (!s.r.empty() && !(s.box_length > 0.0)) throw std::invalid_argument("write_snapshot_hdf5: box_length <= 0");
  std::string image;
  {
    const std::lock_guard<std::mutex> lock(hdf5_lock());
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    try {
      image = build_image(s);
    } catch (const Hdf5Failure& e) {
      throw InputError(fmt::format("cannot write snapshot '{}': the HDF5 library failed at '{}'", path, e.what()));
    }
  }
  write_file_atomically(path, image);
}

Snapshot read_snapshot_hdf5(const std::string& path) {
  return detail::read_snapshot_hdf5_image(path, detail::read_file(path, "snapshot"));
}

}  // namespace roughcool::sim
