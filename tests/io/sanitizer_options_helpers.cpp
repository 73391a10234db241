// Sanitizer defaults for vseeds_io_tests (read by ASan/LSan only; inert in normal builds).
//
// teem's reader leaks a few KB of its own parse state on malformed NRRDs, which the bad-input
// tests feed it on purpose (see tests/fuzz/lsan.supp, which the fuzzers use). Suppressing only
// leaks allocated under _nrrdRead keeps every leak of our own visible; the suppression needs
// full malloc stacks to see that frame.
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }
extern "C" const char* __lsan_default_suppressions() { return "leak:_nrrdRead\n"; }
