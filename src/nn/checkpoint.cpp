#include "hernav/nn/checkpoint.hpp"

#include <bit>
#include <cstring>

#include "hernav/core/files.hpp"

namespace hernav::nn {
namespace {

static_assert(std::endian::native == std::endian::little, "checkpoints are written little-endian");
constexpr char magic[8] = {'H', 'E', 'R', 'N', 'A', 'V', 'C', 'K'};

template <class T>
void append(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

std::string shape_str(const std::vector<std::int64_t>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

std::int64_t element_count(const std::vector<std::int64_t>& shape) {
  std::int64_t n = 1;
  for (const auto d : shape) n *= d;
  return n;
}

// Reads fixed-size fields from a byte range, failing (never reading) past its end.
class Cursor {
 public:
  Cursor(std::string_view bytes, std::size_t start, const std::string& source)
      : bytes_(bytes), pos_(start), source_(source) {}
  template <class T>
  T take(const std::string& what) {
    T value;
    std::memcpy(&value, need(sizeof(T), what), sizeof(T));
    return value;
  }
  std::string_view take_bytes(std::uint64_t n, const std::string& what) {
    const char* p = need(n, what);
    return {p, static_cast<std::size_t>(n)};
  }
  bool done() const { return pos_ == bytes_.size(); }

 private:
  const char* need(std::uint64_t n, const std::string& what) {
    if (n > bytes_.size() - pos_)
      fail(source_, ": damaged: ", what, " at offset ", pos_, " runs past the end (", bytes_.size(), " bytes)");
    const char* p = bytes_.data() + pos_;
    pos_ += static_cast<std::size_t>(n);
    return p;
  }
  std::string_view bytes_;
  std::size_t pos_;
  const std::string& source_;
};

}  // namespace

std::size_t dtype_size(DType type) {
  switch (type) {
    case DType::f32: case DType::i32: return 4;
    case DType::f64: case DType::i64: case DType::u64: return 8;
    case DType::u8: return 1;
  }
  return 0;
}

const char* dtype_name(DType type) {
  switch (type) {
    case DType::f32: return "f32";
    case DType::f64: return "f64";
    case DType::i32: return "i32";
    case DType::i64: return "i64";
    case DType::u8: return "u8";
    case DType::u64: return "u64";
  }
  return "unknown";
}

void Checkpoint::put(const std::string& name, DType dtype, std::vector<std::int64_t> shape, const void* data,
                     std::size_t bytes) {
  if (static_cast<std::size_t>(element_count(shape)) * dtype_size(dtype) != bytes)
    fail("checkpoint: entry '", name, "': ", bytes, " bytes do not fit shape ", shape_str(shape), " of ",
         dtype_name(dtype));
  CheckpointEntry entry{name, dtype, std::move(shape), std::string(static_cast<const char*>(data), bytes)};
  for (auto& e : entries_)
    if (e.name == name) {
      e = std::move(entry);
      return;
    }
  entries_.push_back(std::move(entry));
}

template <class T>
void Checkpoint::put_array(const std::string& name, std::span<const T> values, std::vector<std::int64_t> shape) {
  if (shape.empty()) shape = {static_cast<std::int64_t>(values.size())};
  put(name, dtype_of<T>(), std::move(shape), values.data(), values.size_bytes());
}

void Checkpoint::put_int(const std::string& name, std::int64_t value) { put(name, DType::i64, {}, &value, 8); }

void Checkpoint::put_text(const std::string& name, const std::string& text) {
  put(name, DType::u8, {static_cast<std::int64_t>(text.size())}, text.data(), text.size());
}

bool Checkpoint::has(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return true;
  return false;
}

const CheckpointEntry& Checkpoint::get(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e;
  fail(source_, ": has no entry '", name, "'");
}

template <class T>
void Checkpoint::read_array(const std::string& name, std::span<T> out, const std::vector<std::int64_t>* shape) const {
  const CheckpointEntry& e = get(name);
  if (e.dtype != dtype_of<T>())
    fail(source_, ": entry '", name, "' holds ", dtype_name(e.dtype), ", expected ", dtype_name(dtype_of<T>()));
  if (shape ? e.shape != *shape : e.bytes.size() != out.size_bytes())
    fail(source_, ": entry '", name, "' has shape ", shape_str(e.shape), ", expected ",
         shape ? shape_str(*shape) : shape_str({static_cast<std::int64_t>(out.size())}));
  if (e.bytes.size() != out.size_bytes())
    fail(source_, ": entry '", name, "' holds ", e.bytes.size(), " bytes, expected ", out.size_bytes());
  if (!e.bytes.empty()) std::memcpy(out.data(), e.bytes.data(), e.bytes.size());  // an empty span may be null
}

std::int64_t Checkpoint::get_int(const std::string& name) const {
  std::int64_t value = 0;
  const std::vector<std::int64_t> scalar;
  read_array(name, std::span<std::int64_t>(&value, 1), &scalar);
  return value;
}

std::string Checkpoint::get_text(const std::string& name) const {
  const CheckpointEntry& e = get(name);
  if (e.dtype != DType::u8) fail(source_, ": entry '", name, "' holds ", dtype_name(e.dtype), ", expected text");
  return e.bytes;
}

std::string Checkpoint::serialize() const {
  // The payload is written straight after a placeholder header (no second copy of a large
  // replay buffer), then the header is filled in.
  std::size_t total = header_size;
  for (const auto& e : entries_) total += 4 + e.name.size() + 4 + 8 * e.shape.size() + 8 + e.bytes.size();
  std::string out(header_size, '\0');
  out.reserve(total);
  for (const auto& e : entries_) {
    append(out, static_cast<std::uint32_t>(e.name.size()));
    out += e.name;
    append(out, static_cast<std::uint8_t>(e.dtype));
    append(out, static_cast<std::uint8_t>(e.shape.size()));
    append(out, std::uint16_t{0});
    for (const auto d : e.shape) append(out, static_cast<std::uint64_t>(d));
    append(out, static_cast<std::uint64_t>(e.bytes.size()));
    out += e.bytes;
  }
  std::string header(magic, sizeof magic);
  append(header, format_version);
  append(header, static_cast<std::uint32_t>(entries_.size()));
  append(header, static_cast<std::uint64_t>(out.size() - header_size));
  append(header, crc32_of(out.data() + header_size, out.size() - header_size));
  append(header, std::uint32_t{0});
  out.replace(0, header_size, header);
  return out;
}

Checkpoint Checkpoint::parse(std::string_view bytes, const std::string& source) {
  if (bytes.size() < header_size)
    fail(source, ": truncated: ", bytes.size(), " bytes, shorter than the ", header_size, "-byte header");
  if (std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    fail(source, ": not a hernav checkpoint (wrong magic number)");
  Cursor header(bytes.substr(0, header_size), sizeof magic, source);
  const auto version = header.take<std::uint32_t>("version");
  const auto count = header.take<std::uint32_t>("entry count");
  const auto payload_size = header.take<std::uint64_t>("payload size");
  const auto crc = header.take<std::uint32_t>("checksum");
  if (version > format_version)
    fail(source, ": format version ", version, " is newer than this build reads (", format_version,
         "); update hernav");
  if (version == 0) fail(source, ": damaged: format version 0");
  const std::uint64_t available = bytes.size() - header_size;
  if (payload_size > available)
    fail(source, ": truncated: ", bytes.size(), " bytes, expected ", header_size + payload_size);
  if (payload_size < available)
    fail(source, ": damaged: ", available - payload_size, " unexpected bytes after the payload");
  const std::string_view payload = bytes.substr(header_size);
  if (crc32_of(payload.data(), payload.size()) != crc)
    fail(source, ": checksum mismatch: the file is damaged");

  Checkpoint out;
  out.source_ = source;
  Cursor cursor(bytes, header_size, source);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::string what = cat("entry ", i);
    CheckpointEntry e;
    const auto name_size = cursor.take<std::uint32_t>(what + " name length");
    e.name = std::string(cursor.take_bytes(name_size, what + " name"));
    const auto type = cursor.take<std::uint8_t>(what + " dtype");
    if (type < 1 || type > 6) fail(source, ": damaged: entry '", e.name, "' has unknown dtype ", int(type));
    e.dtype = static_cast<DType>(type);
    const auto rank = cursor.take<std::uint8_t>(what + " rank");
    cursor.take<std::uint16_t>(what + " padding");
    std::uint64_t elements = 1;
    for (int d = 0; d < rank; ++d) {
      const auto dim = cursor.take<std::uint64_t>(what + " shape");
      if (dim > (1ull << 40)) fail(source, ": damaged: entry '", e.name, "' has dimension ", dim);
      elements *= dim;
      if (elements > (1ull << 40)) fail(source, ": damaged: entry '", e.name, "' is impossibly large");
      e.shape.push_back(static_cast<std::int64_t>(dim));
    }
    const auto size = cursor.take<std::uint64_t>(what + " byte count");
    if (size != elements * dtype_size(e.dtype))
      fail(source, ": damaged: entry '", e.name, "' holds ", size, " bytes for shape ", shape_str(e.shape), " of ",
           dtype_name(e.dtype));
    e.bytes = std::string(cursor.take_bytes(size, "entry '" + e.name + "' data"));
    if (out.has(e.name)) fail(source, ": damaged: entry '", e.name, "' appears twice");
    out.entries_.push_back(std::move(e));
  }
  if (!cursor.done()) fail(source, ": damaged: bytes left after the last of ", count, " entries");
  return out;
}

void Checkpoint::save(const std::filesystem::path& path) const { write_file_atomic(path, serialize()); }

Checkpoint Checkpoint::load(const std::filesystem::path& path) { return parse(read_file(path), path.string()); }

template <class T>
void put_params(Checkpoint& checkpoint, const std::string& prefix, const Params<T>& params) {
  for (const auto& t : params.tensors()) {
    std::vector<std::int64_t> shape;
    for (int i = 0; i < t.shape.rank(); ++i) shape.push_back(t.shape[i]);
    checkpoint.put_array(prefix + t.name, params.values().subspan(t.offset, t.size), shape);
  }
}

template <class T>
void get_params(const Checkpoint& checkpoint, const std::string& prefix, Params<T>& params) {
  for (const auto& t : params.tensors()) {
    std::vector<std::int64_t> shape;
    for (int i = 0; i < t.shape.rank(); ++i) shape.push_back(t.shape[i]);
    checkpoint.read_array(prefix + t.name, params.values().subspan(t.offset, t.size), &shape);
  }
}

template <class T>
void put_adam(Checkpoint& checkpoint, const std::string& prefix, Adam<T>& adam) {
  checkpoint.put_array<T>(prefix + "m", adam.first_moment());
  checkpoint.put_array<T>(prefix + "v", adam.second_moment());
  checkpoint.put_int(prefix + "t", adam.steps());
}

template <class T>
void get_adam(const Checkpoint& checkpoint, const std::string& prefix, Adam<T>& adam) {
  const std::vector<std::int64_t> shape{static_cast<std::int64_t>(adam.first_moment().size())};
  checkpoint.read_array(prefix + "m", adam.first_moment(), &shape);
  checkpoint.read_array(prefix + "v", adam.second_moment(), &shape);
  adam.set_steps(checkpoint.get_int(prefix + "t"));
}

#define HERNAV_CHECKPOINT_TYPE(T)                                                                         \
  template void Checkpoint::put_array(const std::string&, std::span<const T>, std::vector<std::int64_t>); \
  template void Checkpoint::read_array(const std::string&, std::span<T>, const std::vector<std::int64_t>*) const;
HERNAV_CHECKPOINT_TYPE(float)
HERNAV_CHECKPOINT_TYPE(double)
HERNAV_CHECKPOINT_TYPE(std::int32_t)
HERNAV_CHECKPOINT_TYPE(std::int64_t)
HERNAV_CHECKPOINT_TYPE(std::uint8_t)
HERNAV_CHECKPOINT_TYPE(std::uint64_t)
#undef HERNAV_CHECKPOINT_TYPE
template void put_params(Checkpoint&, const std::string&, const Params<float>&);
template void put_params(Checkpoint&, const std::string&, const Params<double>&);
template void get_params(const Checkpoint&, const std::string&, Params<float>&);
template void get_params(const Checkpoint&, const std::string&, Params<double>&);
template void put_adam(Checkpoint&, const std::string&, Adam<float>&);
template void put_adam(Checkpoint&, const std::string&, Adam<double>&);
template void get_adam(const Checkpoint&, const std::string&, Adam<float>&);
template void get_adam(const Checkpoint&, const std::string&, Adam<double>&);

std::string run_id_of(const Checkpoint& checkpoint) {
  return checkpoint.has("lineage.run") ? checkpoint.get_text("lineage.run") : "";
}

}  // namespace hernav::nn
