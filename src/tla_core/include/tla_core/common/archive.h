// The binary form of a component's state in a checkpoint: fixed-width little-endian numbers,
// length-prefixed strings and arrays, each value preceded by nothing but its bytes. A writer
// appends to one buffer; a reader walks it and throws InvalidInput naming the checkpoint part
// on anything short or malformed, so a damaged checkpoint is reported, never half-loaded.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tla_core/common/types.h"

namespace tla {

class ArchiveWriter {
 public:
  void u64(std::uint64_t value);
  void i64(std::int64_t value);
  void f64(double value);
  void f32(float value);
  void boolean(bool value) { u64(value ? 1 : 0); }
  void string(std::string_view text);
  void floats(const float* data, std::size_t count);
  void floats(const std::vector<float>& values) { floats(values.data(), values.size()); }
  void int32s(const std::int32_t* data, std::size_t count);
  void vector(const Vector& v);
  void matrix(const Matrix& m);
  // Bytes whose count the reader knows from what came before.
  void raw_bytes(const void* data, std::size_t size) { raw(data, size); }
  // A section's tag, checked by ArchiveReader::expect: a reader out of step with the writer stops
  // at the first section instead of reading one component's bytes as another's.
  void tag(std::string_view name) { string(name); }

  const std::string& bytes() const { return bytes_; }
  std::string release() { return std::move(bytes_); }

 private:
  void raw(const void* data, std::size_t size);
  std::string bytes_;
};

class ArchiveReader {
 public:
  // source names the data in error messages (e.g. "resume/step_5000/state.bin").
  ArchiveReader(std::string_view bytes, std::string source);

  std::uint64_t u64();
  std::int64_t i64();
  double f64();
  float f32();
  bool boolean();
  std::string string();
  std::vector<float> floats();
  // Reads floats into a buffer whose size the reader knows; throws unless the stored count is size.
  void floats_into(float* data, std::size_t size, std::string_view what);
  void int32s_into(std::int32_t* data, std::size_t size, std::string_view what);
  Vector vector();
  Matrix matrix();
  // Reads a tag; throws InvalidInput unless it is `name`.
  void expect(std::string_view name);
  // Bytes whose count the caller knows from what came before.
  void raw_bytes(void* data, std::size_t size) { raw(data, size); }
  bool done() const { return position_ == bytes_.size(); }
  // Throws InvalidInput unless every byte was read.
  void expect_done() const;
  const std::string& source() const { return source_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void raw(void* data, std::size_t size);
  std::size_t count(std::size_t element_size);
  std::string_view bytes_;
  std::string source_;
  std::size_t position_ = 0;
};

}  // namespace tla
