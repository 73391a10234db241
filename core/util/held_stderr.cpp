// fd 2 redirected to a memfd with dup2, and back; C stdio's stderr is flushed at each switch.
#include "held_stderr.h"

#include <cstdio>
#include <iostream>
#include <mutex>

#include <sys/mman.h>
#include <unistd.h>

namespace vs {
namespace {

std::recursive_mutex g_stderr_mutex;
thread_local int t_depth = 0;

void flush_both() {
    std::fflush(stderr);
    std::cerr.flush();
}

}  // namespace

bool HeldStderr::holds() {
#ifdef VSEEDS_SANITIZED
    return false;
#else
    return true;
#endif
}

HeldStderr::HeldStderr() {
    g_stderr_mutex.lock();
    if (t_depth++ > 0 || !holds()) return;  // the outer scope holds it already
    held_ = ::memfd_create("vseeds-held-stderr", MFD_CLOEXEC);
    if (held_ < 0) return;  // stderr stays as it is: chatter is better than a failed load
    flush_both();
    saved_ = ::dup(2);
    if (saved_ < 0 || ::dup2(held_, 2) < 0) {
        if (saved_ >= 0) ::close(saved_);
        saved_ = -1;
    }
}

HeldStderr::~HeldStderr() {
    if (saved_ >= 0) {
        flush_both();
        ::dup2(saved_, 2);
        ::close(saved_);
    }
    if (held_ >= 0) ::close(held_);
    --t_depth;
    g_stderr_mutex.unlock();
}

std::string HeldStderr::text() const {
    if (held_ < 0) return {};
    flush_both();
    std::string text(64 * 1024, '\0');
    const ssize_t n = ::pread(held_, text.data(), text.size(), 0);
    text.resize(n > 0 ? std::size_t(n) : 0);
    return text;
}

}  // namespace vs
