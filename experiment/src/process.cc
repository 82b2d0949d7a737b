#include "steadymap/experiment/process.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>

#include "steadymap/formats/core/error.h"

namespace steadymap {

namespace {

std::vector<char*> argv_of(const std::string& exe, const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  return argv;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

// fork + exec with stdout (or only stderr, when stdout_path is given) appended to log_path; returns the
// exit status (128 + signal).
int spawn_and_wait(const std::string& exe, const std::vector<std::string>& args, const std::string& log_path,
                   const std::string& stdout_path) {
  std::vector<char*> argv = argv_of(exe, args);
  const pid_t pid = fork();
  if (pid < 0) throw InputError("experiment: cannot fork a job process");
  if (pid == 0) {
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    if (!stdout_path.empty()) {
      const int out = ::open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out >= 0) dup2(out, STDOUT_FILENO), close(out);
    }
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return wait_for(pid);
}

int spawn_and_capture(const std::string& exe, const std::vector<std::string>& args, std::string* output, std::size_t limit) {
  std::vector<char*> argv = argv_of(exe, args);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw InputError("experiment: cannot make a pipe to a child process");
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]), close(fds[1]);
    throw InputError("experiment: cannot fork a process");
  }
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) dup2(in, STDIN_FILENO), close(in);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  close(fds[1]);
  output->clear();
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    output->append(buffer, std::min(static_cast<std::size_t>(n), limit - std::min(limit, output->size())));
  }
  close(fds[0]);
  return wait_for(pid);
}

std::string self_executable() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw InputError("experiment: cannot find the steadymap executable (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

}  // namespace steadymap
