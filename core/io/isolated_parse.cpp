// fork, parse, wait: a child's death by signal is reported rather than shared.
#include "core/io/isolated_parse.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

namespace vs::io {

std::string isolated_parse_problem(const std::function<void()>& parse, int seconds) {
    const pid_t child = ::fork();
    if (child < 0) return std::string("cannot start the header check (") + std::strerror(errno) + ")";
    if (child == 0) {
        // The process's own handlers (a crash reporter, a fuzzer's) must not treat the child's
        // death as the parent's: the default action lets the parent see the signal.
        for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, SIG_DFL);
        // The library's assertion text would otherwise reach the user's terminal as our output.
        const int null = ::open("/dev/null", O_WRONLY);
        if (null >= 0) ::dup2(null, STDERR_FILENO);
        try {
            parse();
        } catch (...) {
        }
        ::_exit(0);  // no atexit handlers or stdio flushes of the parent's state
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    int status = 0;
    for (auto wait = std::chrono::microseconds(50);; wait = std::min(wait * 2, std::chrono::microseconds(20000))) {
        const pid_t done = ::waitpid(child, &status, WNOHANG);
        if (done == child) break;
        if (done < 0 && errno != EINTR) return std::string("lost the header check (") + std::strerror(errno) + ")";
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(child, SIGKILL);
            ::waitpid(child, &status, 0);
            return "took longer than " + std::to_string(seconds) + " s to parse";
        }
        std::this_thread::sleep_for(wait);
    }
    if (WIFSIGNALED(status))
        return "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + ::strsignal(WTERMSIG(status)) + ")";
    // The child ends with 0 unless something cut it short (a sanitizer's report, an exit() in
    // the library): the parse did not finish either way.
    if (WEXITSTATUS(status) != 0) return "ended with status " + std::to_string(WEXITSTATUS(status));
    return "";
}

}  // namespace vs::io
