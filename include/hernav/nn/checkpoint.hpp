// A versioned binary container of named arrays: network parameters, optimiser moments, counters,
// RNG state, a replay buffer. Layout (little-endian):
//   header  "HERNAVCK" | u32 format version | u32 entry count | u64 payload bytes | u32 CRC-32 of payload | u32 0
//   payload per entry: u32 name length | name | u8 dtype | u8 rank | u16 0 | u64 dims[rank] | u64 bytes | data
// Written with write_file_atomic. Loading checks size, magic, version, checksum and every entry's
// bounds before reading it, and throws one hernav::Error line naming the file and the problem.
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "hernav/nn/optim.hpp"
#include "hernav/nn/params.hpp"

namespace hernav::nn {

enum class DType : std::uint8_t { f32 = 1, f64 = 2, i32 = 3, i64 = 4, u8 = 5, u64 = 6 };
std::size_t dtype_size(DType type);
const char* dtype_name(DType type);
template <class T>
constexpr DType dtype_of() {
  if constexpr (std::is_same_v<T, float>) return DType::f32;
  else if constexpr (std::is_same_v<T, double>) return DType::f64;
  else if constexpr (std::is_same_v<T, std::int32_t>) return DType::i32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return DType::i64;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return DType::u8;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return DType::u64;
  else static_assert(sizeof(T) == 0, "no checkpoint dtype for this type");
}

struct CheckpointEntry {
  std::string name;
  DType dtype = DType::u8;
  std::vector<std::int64_t> shape;  // empty: a scalar
  std::string bytes;
};

class Checkpoint {
 public:
  static constexpr std::uint32_t format_version = 1;
  static constexpr std::size_t header_size = 32;

  // Adds an entry, replacing one of the same name.
  void put(const std::string& name, DType dtype, std::vector<std::int64_t> shape, const void* data,
           std::size_t bytes);
  template <class T>
  void put_array(const std::string& name, std::span<const T> values, std::vector<std::int64_t> shape = {});
  void put_int(const std::string& name, std::int64_t value);
  void put_text(const std::string& name, const std::string& text);

  bool has(const std::string& name) const;
  const CheckpointEntry& get(const std::string& name) const;  // an Error when missing
  // Copies an entry into `out`, which must match its dtype and element count; `shape`, when
  // given, must match too.
  template <class T>
  void read_array(const std::string& name, std::span<T> out, const std::vector<std::int64_t>* shape = nullptr) const;
  std::int64_t get_int(const std::string& name) const;
  std::string get_text(const std::string& name) const;
  const std::vector<CheckpointEntry>& entries() const { return entries_; }

  std::string serialize() const;
  // `source` names the bytes in error messages (the file path).
  static Checkpoint parse(std::string_view bytes, const std::string& source);
  void save(const std::filesystem::path& path) const;
  static Checkpoint load(const std::filesystem::path& path);

 private:
  std::vector<CheckpointEntry> entries_;
  std::string source_ = "checkpoint";
};

// The id of the run that wrote a checkpoint (core/run_id.hpp; its "lineage.run" text), or empty
// for a checkpoint from before run ids.
std::string run_id_of(const Checkpoint& checkpoint);

// A network's parameters, one entry per tensor named prefix + tensor name ("online." + "fc.weight").
template <class T>
void put_params(Checkpoint& checkpoint, const std::string& prefix, const Params<T>& params);
// Loads them back; every tensor the network has must be there with its dtype and shape.
template <class T>
void get_params(const Checkpoint& checkpoint, const std::string& prefix, Params<T>& params);

// Adam's state, in this order: prefix + "m" and "v" (f32/f64 arrays of shape [parameter count]),
// then "t" (the step count, i64). Both trainers keep it under "adam." (ae_latest.ckpt, agent_latest.ckpt).
template <class T>
void put_adam(Checkpoint& checkpoint, const std::string& prefix, Adam<T>& adam);
template <class T>
void get_adam(const Checkpoint& checkpoint, const std::string& prefix, Adam<T>& adam);

}  // namespace hernav::nn
