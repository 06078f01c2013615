#include "fishsim/video_writer.h"

#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>

namespace fishsim {
namespace {

// A shell word: single-quoted, with embedded quotes escaped.
std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string VideoWriter::Check() {
  if (std::system("ffmpeg -version >/dev/null 2>&1") != 0)
    return "ffmpeg cannot be run (install it: apt-get install ffmpeg)";
  return "";
}

VideoWriter::~VideoWriter() {
  if (pipe_ != nullptr) Abort();
}

std::string VideoWriter::Open(const std::string& path, int width, int height, double fps) {
  path_ = path;
  tmp_ = path + ".tmp";
  frame_bytes_ = static_cast<size_t>(width) * static_cast<size_t>(height) * 3;
  // A dead ffmpeg must surface as a failed write, not kill fishsim.
  std::signal(SIGPIPE, SIG_IGN);
  char geometry[64];
  std::snprintf(geometry, sizeof geometry, "-s %dx%d -r %.6g", width, height, fps);
  const std::string cmd =
      // In a session of its own (setsid): a terminal's Ctrl-C goes to fishsim's process group
      // only, and fishsim ends the stream, so that ffmpeg finishes the file it has.
      std::string("exec setsid -w ffmpeg -nostdin -y -loglevel error -f rawvideo -pix_fmt rgb24 ") +
      geometry +
      " -i - -vf vflip -c:v libx264 -preset superfast -crf 20 -pix_fmt yuv420p "
      "-movflags +faststart -f mp4 " +
      Quote(tmp_);
  pipe_ = popen(cmd.c_str(), "w");
  if (pipe_ == nullptr) return "cannot start ffmpeg";
  return "";
}

bool VideoWriter::Write(const std::vector<std::uint8_t>& rgb) {
  return pipe_ != nullptr && rgb.size() == frame_bytes_ &&
         std::fwrite(rgb.data(), 1, rgb.size(), pipe_) == rgb.size();
}

std::string VideoWriter::Finish() {
  if (pipe_ == nullptr) return "not open";
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  std::error_code ec;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(tmp_, ec);
    return "ffmpeg failed (exit status " +
           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  }
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::filesystem::remove(tmp_, ec);
    return "cannot move the video into place: " + ec.message();
  }
  return "";
}

void VideoWriter::Abort() {
  if (pipe_ != nullptr) pclose(pipe_);
  pipe_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

}  // namespace fishsim
