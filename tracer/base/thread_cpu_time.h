#pragma once
// CPU time of the calling thread: what it ran, not how long it waited for a
// core. A frame's render threads' CPU time beside its wall time says whether
// they had the cores (about wall x threads) or another process took some.
namespace tracer {

// Milliseconds of CPU the calling thread has used since it started
// (CLOCK_THREAD_CPUTIME_ID; a few hundred ns a call, no lock); 0 when the
// system has no such clock.
double thread_cpu_ms();

}  // namespace tracer
