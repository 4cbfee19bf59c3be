// The one way an input file's bytes enter the product: a regular file (not a folder, a FIFO or
// a device), of bounded size, read without blocking. Every failure is an InputError naming the
// file and what was expected.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace overtake::base {

/// Text inputs (scenarios, vehicle specs, tire property files, outlines, manifests) [bytes].
inline constexpr std::uintmax_t kMaxTextInputBytes = 4u << 20;
/// Surface meshes (STL) [bytes].
inline constexpr std::uintmax_t kMaxMeshInputBytes = 1u << 30;

/// The contents of `path`, a `what` ("scenario file", "tire property file"): throws InputError
/// when it is missing, not a regular file, unreadable or larger than `max_bytes`.
std::string read_input_file(const std::filesystem::path& path, const std::string& what,
                            std::uintmax_t max_bytes = kMaxTextInputBytes);

/// Throws InputError unless `path` is an existing, readable regular file (binary inputs that a
/// library opens itself: HDF5 datasets and models).
void check_input_file(const std::filesystem::path& path, const std::string& what);

/// What check_input_file would refuse, without the file's name; empty when the file is usable.
std::string input_file_problem(const std::filesystem::path& path, const std::string& what);

/// FNV-1a 64 of `bytes`: the fingerprint by which files and configurations are recognised (a
/// model's training datasets and modes file, a body's outline and surface, a run's configuration).
std::uint64_t fnv1a64(std::string_view bytes);
/// FNV-1a 64 of the bytes of the file `path`, read in blocks (any size); BadFile when it cannot
/// be read.
std::uint64_t fnv1a64_file(const std::filesystem::path& path);
/// to_hex(fnv1a64_file(path)), remembered per file (its path, size and modification time) for the
/// life of the process: a sweep of thousands of studies on one vehicle reads its surface once.
/// Thread-safe.
std::string file_fingerprint(const std::filesystem::path& path);
/// A 64-bit value as 16 lower-case hexadecimal digits, as files record fingerprints.
std::string to_hex(std::uint64_t value);

}  // namespace overtake::base
