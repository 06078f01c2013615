#include "fishsim/video_writer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace fishsim {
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
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const std::vector<std::string> args = {
      "ffmpeg",   "-nostdin",  "-y",         "-loglevel", "error", "-f",
      "rawvideo", "-pix_fmt",  "rgb24",      "-s",        size,    "-r",
      rate,       "-i",        "-",          "-vf",       "vflip", "-c:v",
      "libx264",  "-preset",   "superfast",  "-crf",      "20",    "-pix_fmt",
      "yuv420p",  "-movflags", "+faststart", "-f",        "mp4",   tmp_};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return "cannot start ffmpeg (no pipe)";
  // ffmpeg reads the pipe on its stdin, in a session of its own from its first instruction
  // (POSIX_SPAWN_SETSID): a terminal's Ctrl-C goes to fishsim's process group only, and fishsim
  // ends the stream so that ffmpeg finishes the file it has. (Through a shell and setsid(1),
  // a Ctrl-C in the first moments could reach the launcher before it left the group.)
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSID);
  const int rc = posix_spawnp(&pid_, "ffmpeg", &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    pid_ = -1;
    return std::string("cannot start ffmpeg: ") + std::strerror(rc);
  }
  pipe_ = fdopen(fds[1], "w");
  if (pipe_ == nullptr) {
    close(fds[1]);
    Wait();
    return "cannot start ffmpeg (no stream)";
  }
  return "";
}

bool VideoWriter::Write(const std::vector<std::uint8_t>& rgb) {
  return pipe_ != nullptr && rgb.size() == frame_bytes_ &&
         std::fwrite(rgb.data(), 1, rgb.size(), pipe_) == rgb.size();
}

int VideoWriter::Close() {
  if (pipe_ != nullptr) std::fclose(pipe_);
  pipe_ = nullptr;
  return Wait();
}

int VideoWriter::Wait() {
  if (pid_ <= 0) return -1;
  int status = 0;
  pid_t got;
  do {
    got = waitpid(pid_, &status, 0);
  } while (got < 0 && errno == EINTR);
  pid_ = -1;
  return got < 0 ? -1 : status;
}

std::string VideoWriter::Finish() {
  if (pipe_ == nullptr) return "not open";
  const int status = Close();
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
  Close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

}  // namespace fishsim
