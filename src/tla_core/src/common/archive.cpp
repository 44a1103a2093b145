#include "tla_core/common/archive.h"

#include <cstring>

#include "tla_core/common/error.h"

namespace tla {

// The byte order is the machine's: every x86-64 and ARM64 machine this runs on is little-endian.
static_assert(sizeof(double) == 8 && sizeof(float) == 4, "archive: IEEE-754 float and double expected");

void ArchiveWriter::raw(const void* data, std::size_t size) { bytes_.append(static_cast<const char*>(data), size); }
void ArchiveWriter::u64(std::uint64_t value) { raw(&value, sizeof(value)); }
void ArchiveWriter::i64(std::int64_t value) { raw(&value, sizeof(value)); }
void ArchiveWriter::f64(double value) { raw(&value, sizeof(value)); }
void ArchiveWriter::f32(float value) { raw(&value, sizeof(value)); }

void ArchiveWriter::string(std::string_view text) {
  u64(text.size());
  raw(text.data(), text.size());
}

void ArchiveWriter::floats(const float* data, std::size_t count) {
  u64(count);
  raw(data, count * sizeof(float));
}

void ArchiveWriter::int32s(const std::int32_t* data, std::size_t count) {
  u64(count);
  raw(data, count * sizeof(std::int32_t));
}

void ArchiveWriter::vector(const Vector& v) { floats(v.data(), static_cast<std::size_t>(v.size())); }

void ArchiveWriter::matrix(const Matrix& m) {
  u64(static_cast<std::uint64_t>(m.rows()));
  u64(static_cast<std::uint64_t>(m.cols()));
  raw(m.data(), static_cast<std::size_t>(m.size()) * sizeof(float));
}

ArchiveReader::ArchiveReader(std::string_view bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}

void ArchiveReader::fail(const std::string& what) const {
  throw InvalidInput(source_ + ": " + what + " (at byte " + std::to_string(position_) + " of " +
                     std::to_string(bytes_.size()) + ")");
}

void ArchiveReader::raw(void* data, std::size_t size) {
  if (bytes_.size() - position_ < size) fail("truncated");
  std::memcpy(data, bytes_.data() + position_, size);
  position_ += size;
}

std::size_t ArchiveReader::count(std::size_t element_size) {
  const std::uint64_t n = u64();
  if (n > (bytes_.size() - position_) / element_size) fail("truncated: a count of " + std::to_string(n) + " runs past the end");
  return static_cast<std::size_t>(n);
}

std::uint64_t ArchiveReader::u64() {
  std::uint64_t value = 0;
  raw(&value, sizeof(value));
  return value;
}

std::int64_t ArchiveReader::i64() {
  std::int64_t value = 0;
  raw(&value, sizeof(value));
  return value;
}

double ArchiveReader::f64() {
  double value = 0;
  raw(&value, sizeof(value));
  return value;
}

float ArchiveReader::f32() {
  float value = 0;
  raw(&value, sizeof(value));
  return value;
}

bool ArchiveReader::boolean() {
  const std::uint64_t value = u64();
  if (value > 1) fail("expected a boolean, got " + std::to_string(value));
  return value == 1;
}

std::string ArchiveReader::string() {
  const std::size_t n = count(1);
  std::string text(bytes_.substr(position_, n));
  position_ += n;
  return text;
}

std::vector<float> ArchiveReader::floats() {
  std::vector<float> values(count(sizeof(float)));
  raw(values.data(), values.size() * sizeof(float));
  return values;
}

void ArchiveReader::floats_into(float* data, std::size_t size, std::string_view what) {
  const std::size_t n = count(sizeof(float));
  if (n != size) fail(std::string(what) + ": expected " + std::to_string(size) + " values, got " + std::to_string(n));
  raw(data, n * sizeof(float));
}

void ArchiveReader::int32s_into(std::int32_t* data, std::size_t size, std::string_view what) {
  const std::size_t n = count(sizeof(std::int32_t));
  if (n != size) fail(std::string(what) + ": expected " + std::to_string(size) + " values, got " + std::to_string(n));
  raw(data, n * sizeof(std::int32_t));
}

Vector ArchiveReader::vector() {
  const std::size_t n = count(sizeof(float));
  Vector v(static_cast<Eigen::Index>(n));
  raw(v.data(), n * sizeof(float));
  return v;
}

Matrix ArchiveReader::matrix() {
  const std::uint64_t rows = u64();
  const std::uint64_t cols = u64();
  if (rows != 0 && cols > (bytes_.size() - position_) / sizeof(float) / rows) fail("truncated matrix");
  Matrix m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  raw(m.data(), static_cast<std::size_t>(m.size()) * sizeof(float));
  return m;
}

void ArchiveReader::expect(std::string_view name) {
  const std::size_t at = position_;
  const std::string found = string();
  if (found != name) {
    position_ = at;
    fail("expected section '" + std::string(name) + "', found '" + found.substr(0, 64) + "'");
  }
}

void ArchiveReader::expect_done() const {
  if (!done()) fail(std::to_string(bytes_.size() - position_) + " bytes left over");
}

}  // namespace tla
