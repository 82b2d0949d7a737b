#include "steadymap/inspectors/isolate.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "steadymap/formats/core/error.h"

namespace steadymap {

int run_isolated(const IsolateConfig& config, const std::function<int()>& work) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) throw InputError(std::string("--isolate: cannot start a child process: ") + std::strerror(errno));
  if (child == 0) {
    if (config.timeout_seconds > 0) {
      std::signal(SIGALRM, SIG_DFL);
      ::alarm(config.timeout_seconds);
    }
    const int code = work();
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    ::_exit(code);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) throw InputError(std::string("--isolate: cannot wait for the child process: ") + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  const int signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (signal == SIGALRM && config.timeout_seconds > 0) {
    std::cerr << "steadymap: error: the HDF5 library did not finish reading " << config.files << " within "
              << config.timeout_seconds << " s (stopped; a corrupt file can make it loop)\n";
  } else {
    std::cerr << "steadymap: error: the HDF5 library crashed reading " << config.files << " (signal " << signal << ")\n";
  }
  return 2;
}

}  // namespace steadymap
