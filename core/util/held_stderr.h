// Holding back what C libraries print on stderr while they read a file (libpng, nifticlib, teem).
#pragma once

#include <string>

namespace vs {

// For its lifetime, file descriptor 2 points at an in-memory file, so a library's own
// diagnostics ("libpng error: IDAT: CRC error", "** ERROR: nifti_convert_n1hdr2nim: bad dim[0]")
// do not reach the user beside the one line the loader reports; text() gives them to the caller,
// and the destructor puts stderr back. Scopes take turns under one process-wide lock (a scope
// nested in another of the same thread does nothing), and what another thread prints meanwhile
// is held too: use it around library calls only, never around a render.
class HeldStderr {
public:
    HeldStderr();
    ~HeldStderr();
    HeldStderr(const HeldStderr&) = delete;
    HeldStderr& operator=(const HeldStderr&) = delete;

    // What was printed so far (at most the first 64 KB).
    std::string text() const;

    // False in sanitizer builds (VSEEDS_SANITIZED), where nothing is held so that a sanitizer's
    // report of a fault inside a library call is never lost.
    static bool holds();

private:
    int held_ = -1, saved_ = -1;
};

}  // namespace vs
