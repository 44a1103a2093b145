// Files that survive a crash at any instant: written to a temporary name, flushed to the disk,
// then renamed over the target (and the directory flushed), so a reader finds the old file or
// the new one, never part of one. Checkpoints and their manifests are written this way.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace tla {

// Throws InvalidInput naming the path if any step fails.
void write_file_durably(const std::string& path, std::string_view bytes);
// The whole file; throws InvalidInput naming the path if it cannot be read.
std::string read_file(const std::string& path);
// Flushes a file written by other means (an appended CSV) to the disk.
void sync_file(const std::string& path);
// CRC-32 (zlib's) of the bytes.
std::uint32_t crc32_of(std::string_view bytes);

}  // namespace tla
