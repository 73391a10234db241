// Running a library's parse of an untrusted file in a child process, so an assertion or a
// crash inside the library becomes an answer instead of the end of ours.
#pragma once

#include <functional>
#include <string>

namespace vs::io {

// Runs `parse` in a forked child whose stderr is discarded, and returns why the child did not
// finish ("was killed by signal 6 (Aborted)", "ended with status 1", "took longer than 60 s"),
// or "" when it finished.
// Whatever `parse` throws ends the child normally: refusing the file is the parent's job when it
// parses again. `parse` must use nothing another thread may hold locked at the fork (no
// progress callbacks into the caller).
std::string isolated_parse_problem(const std::function<void()>& parse, int seconds = 60);

}  // namespace vs::io
