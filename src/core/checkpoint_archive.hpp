// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// A small binary archive for checkpoints: the engines write their state into it section by
/// section (fdem/solver_checkpoint.cpp, dem/model_checkpoint.cpp) and read it back into a model
/// rebuilt from the same scenario.
///
/// Layout (every number in the machine's native byte order and sizes; the endianness mark in the
/// header tells a foreign file from a corrupt one, and such a file is refused, not converted):
///   header   "BRISCKPT" (8 bytes), format version (u32), endianness mark 0x01020304 (u32)
///   payload  sections: section mark (u32), tag (string), the section's values, end mark (u32), tag
///   trailer  payload size in bytes (u64), FNV-1a 64 hash of the payload (u64), "BRISEND." (8 bytes)
/// A value is its bytes; a string is its length (u64) then its bytes; a vector is its length
/// (u64), its element size (u32) and its elements; a vector of vectors is its length (u64) and
/// each inner vector.
///
/// The reader takes the whole stream into memory and checks the header, the trailer and the hash
/// before anything is parsed, so that a truncated, corrupted or foreign file is refused with an
/// InputError (core/error.hpp) naming the file and what was expected before any model state is
/// touched; every later read is bounds-checked against its section as well. The format version
/// must be raised whenever any section's layout changes.
///
/// Use (the engines' save_state/load_state write and read their own sections):
///   std::ofstream out(path, std::ios::binary);
///   core::CheckpointWriter writer(out, path.string());
///   solver.save_state(writer);
///   writer.finish();
/// and, into a model built from the same scenario,
///   std::ifstream in(path, std::ios::binary);
///   core::CheckpointReader reader(in, path.string());
///   solver.load_state(reader);
///   reader.finish();
#include <array>
#include <cstdint>
#include <cstring>
#include <istream>
#include <iterator>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"

namespace brisance::core {

/// The version of the layout this build writes and reads.
// 2: cohesive states carry their plastic work by mode; 3: the gas model keeps each joint's gas group
inline constexpr std::uint32_t checkpoint_format_version = 4;

/// A value the archive stores as its bytes: arithmetic, enum (with a fixed underlying type, so
/// that any stored byte pattern is a valid value) or a trivially copyable class without padding
/// (pairs of ids, arrays of doubles; padding bytes would be written as they happen to be). Pointers,
/// arrays and string views are not values; neither is any class that holds a pointer.
template <typename T>
concept CheckpointValue = std::is_trivially_copyable_v<T> && !std::is_pointer_v<T> && !std::is_array_v<T> &&
                          !std::is_member_pointer_v<T> && !std::is_same_v<std::remove_cv_t<T>, std::string_view>;

namespace checkpoint_detail {

inline constexpr std::array<char, 8> file_magic{'B', 'R', 'I', 'S', 'C', 'K', 'P', 'T'};
inline constexpr std::array<char, 8> end_magic{'B', 'R', 'I', 'S', 'E', 'N', 'D', '.'};
inline constexpr std::uint32_t endianness_mark = 0x01020304u;
inline constexpr std::uint32_t section_mark = 0x5345434Eu;      // "SECN"
inline constexpr std::uint32_t end_section_mark = 0x454E4453u;  // "ENDS"
inline constexpr std::size_t header_size = 8 + 4 + 4;
inline constexpr std::size_t trailer_size = 8 + 8 + 8;

/// FNV-1a 64 over `size` bytes, continuing from `hash` (Fowler, Noll & Vo).
inline std::uint64_t fnv1a(std::uint64_t hash, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 0x100000001b3ull;
  return hash;
}
inline constexpr std::uint64_t fnv1a_start = 0xcbf29ce484222325ull;

}  // namespace checkpoint_detail

/// FNV-1a 64 of the bytes of `values`, continuing from `hash`: a fingerprint of set-up data (a
/// mesh) that a checkpoint stores and checks against the model rebuilt from the scenario.
template <CheckpointValue T>
std::uint64_t checkpoint_fingerprint(const std::vector<T>& values, std::uint64_t hash = checkpoint_detail::fnv1a_start) {
  return checkpoint_detail::fnv1a(hash, values.data(), values.size() * sizeof(T));
}

/// Writes a checkpoint to a stream: the header at construction, then sections of values, then the
/// trailer at finish(). An archive without finish() reads as truncated.
class CheckpointWriter {
public:
  /// Writes the header to `out`; `source` names the file in messages.
  CheckpointWriter(std::ostream& out, std::string source) : out_(out), source_(std::move(source)) {
    raw(checkpoint_detail::file_magic.data(), checkpoint_detail::file_magic.size());
    raw(&checkpoint_format_version, sizeof checkpoint_format_version);
    raw(&checkpoint_detail::endianness_mark, sizeof checkpoint_detail::endianness_mark);
  }

  /// Opens the section `tag` (e.g. "fdem.solver"); sections do not nest.
  void begin_section(std::string_view tag) {
    if (!section_.empty()) throw std::logic_error(fmt::format("checkpoint: section '{}' is still open", section_));
    if (tag.empty()) throw std::logic_error("checkpoint: a section needs a tag");
    section_ = tag;
    write(checkpoint_detail::section_mark);
    write(tag);
  }
  /// Closes the open section.
  void end_section() {
    if (section_.empty()) throw std::logic_error("checkpoint: no section is open");
    write(checkpoint_detail::end_section_mark);
    write(std::string_view(section_));
    section_.clear();
  }

  template <CheckpointValue T>
  void write(const T& value) {
    payload(&value, sizeof(T));
  }
  void write(std::string_view text) {
    write(static_cast<std::uint64_t>(text.size()));
    payload(text.data(), text.size());
  }
  template <CheckpointValue T>
  void write(const std::vector<T>& values) {
    write(static_cast<std::uint64_t>(values.size()));
    write(static_cast<std::uint32_t>(sizeof(T)));
    payload(values.data(), values.size() * sizeof(T));
  }
  template <CheckpointValue T>
  void write(const std::vector<std::vector<T>>& values) {
    write(static_cast<std::uint64_t>(values.size()));
    for (const std::vector<T>& inner : values) write(inner);
  }

  /// Writes the trailer and flushes. Throws Error (exit code 1) if the stream failed anywhere.
  void finish() {
    if (!section_.empty()) throw std::logic_error(fmt::format("checkpoint: section '{}' is still open", section_));
    if (finished_) throw std::logic_error("checkpoint: finish() called twice");
    raw(&payload_size_, sizeof payload_size_);
    raw(&hash_, sizeof hash_);
    raw(checkpoint_detail::end_magic.data(), checkpoint_detail::end_magic.size());
    out_.flush();
    finished_ = true;
    if (!out_) throw Error(ExitCode::failure, fmt::format("checkpoint '{}': writing failed", source_));
  }

  const std::string& source() const { return source_; }

private:
  void raw(const void* data, std::size_t size) {
    if (size > 0) out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  void payload(const void* data, std::size_t size) {
    if (section_.empty()) throw std::logic_error("checkpoint: values go inside a section");
    if (finished_) throw std::logic_error("checkpoint: written after finish()");
    raw(data, size);
    hash_ = checkpoint_detail::fnv1a(hash_, data, size);
    payload_size_ += size;
  }

  std::ostream& out_;
  std::string source_;
  std::string section_;
  std::uint64_t payload_size_ = 0;
  std::uint64_t hash_ = checkpoint_detail::fnv1a_start;
  bool finished_ = false;
};

/// Reads a checkpoint written by CheckpointWriter. Every failure is an InputError that names the
/// file and what was expected; `what` arguments name the value for those messages.
class CheckpointReader {
public:
  /// Reads all of `in` and checks header, trailer and hash; `source` names the file in messages.
  CheckpointReader(std::istream& in, std::string source) : source_(std::move(source)) {
    if (!in) fail("cannot be read (a missing or unreadable file)");
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) fail("reading failed");
    namespace detail = checkpoint_detail;
    if (data_.size() < detail::file_magic.size() ||
        std::memcmp(data_.data(), detail::file_magic.data(), detail::file_magic.size()) != 0)
      fail("not a Brisance checkpoint (expected \"BRISCKPT\" at the start)");
    if (data_.size() < detail::header_size) fail("truncated: the header is incomplete");
    std::uint32_t version = 0, mark = 0;
    std::memcpy(&version, data_.data() + 8, 4);
    std::memcpy(&mark, data_.data() + 12, 4);
    if (mark != detail::endianness_mark)
      fail("written on a machine of another byte order (checkpoints use the native byte order)");
    if (version != checkpoint_format_version)
      fail(fmt::format("format version {}, this build reads version {}", version, checkpoint_format_version));
    if (data_.size() < detail::header_size + detail::trailer_size ||
        std::memcmp(data_.data() + data_.size() - detail::end_magic.size(), detail::end_magic.data(), detail::end_magic.size()) !=
            0)
      fail("truncated: the end mark \"BRISEND.\" is missing (the file was cut short or never finished)");
    std::uint64_t size = 0, hash = 0;
    std::memcpy(&size, data_.data() + data_.size() - detail::trailer_size, 8);
    std::memcpy(&hash, data_.data() + data_.size() - detail::trailer_size + 8, 8);
    const std::size_t found = data_.size() - detail::header_size - detail::trailer_size;
    if (size != found) fail(fmt::format("truncated or padded: {} bytes of data expected, {} found", size, found));
    position_ = detail::header_size;
    end_ = detail::header_size + found;
    if (detail::fnv1a(detail::fnv1a_start, data_.data() + position_, found) != hash)
      fail("corrupted: the checksum of its data does not match");
  }

  /// Enters section `tag`; an InputError names the section found instead.
  void expect_section(std::string_view tag) {
    if (position_ == end_) fail(fmt::format("expected section '{}', found the end of the file", tag));
    if (read<std::uint32_t>("section mark") != checkpoint_detail::section_mark)
      fail(fmt::format("expected section '{}' (misaligned data before it)", tag));
    std::string found;
    read(found, "section tag");
    if (found != tag) fail(fmt::format("expected section '{}', found '{}'", tag, found));
    section_ = tag;
  }
  /// Leaves the current section; an InputError if its values were not all read.
  void end_section() {
    const std::string tag = section_;
    if (read<std::uint32_t>("end of section") != checkpoint_detail::end_section_mark)
      fail(fmt::format("section '{}' holds more than this build reads", tag));
    std::string found;
    read(found, "end of section tag");
    if (found != tag) fail(fmt::format("section '{}' ends as '{}'", tag, found));
    section_.clear();
  }
  /// An InputError unless everything has been read.
  void finish() const {
    if (position_ != end_) fail(fmt::format("{} bytes after the last section this build reads", end_ - position_));
  }

  template <CheckpointValue T>
  void read(T& value, std::string_view what) {
    const char* bytes = take(sizeof(T), what);
    if constexpr (std::is_same_v<T, bool>) {
      // Only 0 and 1 are bools: copying another byte into one would be undefined.
      if (static_cast<unsigned char>(*bytes) > 1) fail(fmt::format("corrupt value of '{}'", what));
      value = *bytes != 0;
    } else {
      std::memcpy(&value, bytes, sizeof(T));
    }
  }
  template <CheckpointValue T>
  T read(std::string_view what) {
    T value{};
    read(value, what);
    return value;
  }
  void read(std::string& text, std::string_view what) {
    const std::uint64_t size = read<std::uint64_t>(what);
    const char* bytes = take(size, what);
    text.assign(bytes, static_cast<std::size_t>(size));
  }
  template <CheckpointValue T>
  void read(std::vector<T>& values, std::string_view what) {
    static_assert(!std::is_same_v<T, bool>, "std::vector<bool> is not stored contiguously");
    const std::uint64_t count = read<std::uint64_t>(what);
    const std::uint32_t element = read<std::uint32_t>(what);
    if (element != sizeof(T)) fail(fmt::format("'{}' has elements of {} bytes, this build expects {}", what, element, sizeof(T)));
    if (count > remaining() / sizeof(T)) fail(fmt::format("truncated inside '{}' ({} entries)", what, count));
    const char* bytes = take(count * sizeof(T), what);
    values.resize(static_cast<std::size_t>(count));
    if (count > 0) std::memcpy(values.data(), bytes, count * sizeof(T));
  }
  template <CheckpointValue T>
  void read(std::vector<std::vector<T>>& values, std::string_view what) {
    const std::uint64_t count = read<std::uint64_t>(what);
    // Each inner vector takes at least its 12-byte size and element size.
    if (count > remaining() / 12) fail(fmt::format("truncated inside '{}' ({} entries)", what, count));
    values.resize(static_cast<std::size_t>(count));
    for (std::vector<T>& inner : values) read(inner, what);
  }
  /// Reads a vector that must have `expected` entries, the size of the model rebuilt from the
  /// scenario; otherwise an InputError "does not match this scenario".
  template <typename Value>
  void read(std::vector<Value>& values, std::size_t expected, std::string_view what) {
    read(values, what);
    expect_count(values.size(), expected, what);
  }
  /// An InputError "does not match this scenario" unless `saved` equals `rebuilt`.
  void expect_count(std::uint64_t saved, std::uint64_t rebuilt, std::string_view what) const {
    if (saved != rebuilt)
      fail(fmt::format("does not match this scenario: it holds {} {}, the model built from the scenario has {}", saved, what,
                       rebuilt));
  }
  /// Throws the InputError "checkpoint '<source>' (section …): <message>".
  [[noreturn]] void fail(std::string_view message) const {
    if (section_.empty()) throw InputError(fmt::format("checkpoint '{}': {}", source_, message));
    throw InputError(fmt::format("checkpoint '{}', section '{}': {}", source_, section_, message));
  }

  const std::string& source() const { return source_; }

private:
  std::size_t remaining() const { return end_ - position_; }
  const char* take(std::uint64_t size, std::string_view what) {
    if (size > remaining()) fail(fmt::format("truncated: '{}' needs {} bytes, {} are left", what, size, remaining()));
    const char* bytes = data_.data() + position_;
    position_ += static_cast<std::size_t>(size);
    return bytes;
  }

  std::string source_;
  std::string data_;
  std::string section_;
  std::size_t position_ = 0, end_ = 0;
};

}  // namespace brisance::core
