#pragma once
// MP4 output through ffmpeg (docs/architecture.md section 9): raw RGB frames, bottom row first as
// GL reads them, piped to `ffmpeg -f rawvideo ... -vf vflip -c:v libx264`. The video is written to
// FILE.tmp and renamed into place only when ffmpeg finished cleanly, so no torn file is left.

#include <sys/types.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace fishsim {

class VideoWriter {
 public:
  /// "" when ffmpeg can be run, else why not (with the fix).
  static std::string Check();

  VideoWriter() = default;
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Starts ffmpeg for width x height frames (even numbers) at fps. Returns "" or the error.
  std::string Open(const std::string& path, int width, int height, double fps);
  /// Sends one frame (width * height * 3 bytes, rows bottom to top). False when ffmpeg is gone.
  bool Write(const std::vector<std::uint8_t>& rgb);
  /// Ends the stream, waits for ffmpeg and renames the file into place. Returns "" or the error.
  std::string Finish();
  /// Stops ffmpeg and removes the partial file.
  void Abort();

 private:
  /// Ends the stream and waits for ffmpeg; its wait status, or -1.
  int Close();
  /// Waits for ffmpeg; its wait status, or -1 if there is none.
  int Wait();

  std::FILE* pipe_ = nullptr;
  pid_t pid_ = -1;
  std::string path_, tmp_;
  size_t frame_bytes_ = 0;
};

}  // namespace fishsim
