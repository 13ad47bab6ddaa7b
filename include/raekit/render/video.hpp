#pragma once
/// H.264 MP4 video through an ffmpeg pipe: frames are streamed to ffmpeg as raw RGB24, never
/// kept in memory.
///
///   raekit::render::check_ffmpeg();              // fail early, before any simulation runs
///   raekit::render::VideoWriter video("run.mp4", 640, 480, {.fps = 30});
///   for (...) video.write(renderer.render(d, "free:overview"));
///   video.close();                               // throws if ffmpeg failed; then run.mp4 exists
///
/// The output is written to a temporary in the same directory and renamed on a successful
/// close(), so a failed or abandoned video never leaves a half-written file under the target
/// name. yuv420p needs an even width and height: odd sizes are padded by one black column/row
/// (the video is then width+1 / height+1).
#include <cstdio>
#include <string>

#include "raekit/render/image.hpp"

namespace raekit::render {

/// Throw std::runtime_error unless `ffmpeg` (a name looked up in PATH, or a path) runs; the
/// message names the Debian package to install (`apt-get install ffmpeg`).
void check_ffmpeg(const std::string& ffmpeg = "ffmpeg");

struct VideoOptions {
  int fps = 30;
  int crf = 23;                      ///< x264 quality: 0 (lossless) .. 51
  std::string preset = "veryfast";   ///< x264 speed preset
  std::string ffmpeg = "ffmpeg";     ///< executable name or path
  /// Throws std::invalid_argument for a bad value (naming the option).
  void validate() const;
};

/// `n` rounded up to even: the encoded video size for frames of size n.
[[nodiscard]] int even_up(int n);

/// RAII over a popen'ed ffmpeg writing `path` (MP4, libx264, yuv420p).
class VideoWriter {
 public:
  /// Checks ffmpeg (check_ffmpeg), then starts it. Throws std::invalid_argument for bad options
  /// or size, std::runtime_error if ffmpeg is missing or cannot start.
  VideoWriter(std::string path, int width, int height, VideoOptions options = {});
  /// Without a successful close(): stops ffmpeg and deletes the temporary (nothing is left).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Stream one frame (must be width x height). Throws std::invalid_argument for a wrong size,
  /// std::runtime_error if ffmpeg died (with its error output); the writer is then closed.
  void write(const Image& frame);
  /// Finish the video: waits for ffmpeg, then renames the temporary to the target. Throws
  /// std::runtime_error with ffmpeg's exit status and error output if it failed (nothing is
  /// left then). Idempotent after success.
  void close();

  [[nodiscard]] long frames() const { return frames_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] bool is_open() const { return pipe_ != nullptr; }

 private:
  void abort_pipe();
  [[nodiscard]] std::string ffmpeg_log() const;

  std::string path_;
  std::string tmp_path_;
  std::string log_path_;
  int width_;
  int height_;
  VideoOptions options_;
  std::FILE* pipe_ = nullptr;
  long frames_ = 0;
  bool closed_ok_ = false;
};

}  // namespace raekit::render
