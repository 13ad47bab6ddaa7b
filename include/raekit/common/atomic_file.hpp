#pragma once
/// Atomic file output: write to a temporary in the same directory, fsync, rename over the target.
#include <filesystem>
#include <string_view>

namespace raekit {

/// Replace `path` with `content` atomically (readers see the old file or the new one, never half).
/// Throws std::runtime_error on I/O failure; the target is untouched then.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// Append one line (a '\n' is added) with a single write(2) on an O_APPEND descriptor and fsync,
/// so concurrent appenders never interleave and a killed process leaves whole lines only. When
/// the write or the fsync fails (a full disk), what was written of the line is cut off again and
/// std::runtime_error names the file and the reason.
void append_line_durable(const std::filesystem::path& path, std::string_view line);

}  // namespace raekit
