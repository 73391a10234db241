// Render threads yield the CPU to interactive ones: the nice value of one thread or of a whole process.
#pragma once

namespace vs {

// The nice value the explorer's render threads and the render server run at: on a machine with
// few cores the explorer keeps its display rate while rendering takes whatever is left, and a
// machine with nothing else to run loses nothing.
inline constexpr int render_nice = 10;

// Sets the calling thread's nice value (threads it starts later inherit it). Best effort: a
// value the system refuses leaves the priority as it was.
void set_this_thread_nice(int nice);

// Sets the nice value of every thread the process has now (Linux keeps one per thread, and
// libraries such as MPI start threads before the arguments are read); threads started later
// inherit their starter's. Throws std::invalid_argument for a value outside 0..19.
void set_process_nice(int nice);

}  // namespace vs
