// The encoding threads run at a lower priority than rendering: llvmpipe's rasteriser threads meet
// at a barrier every frame, and an encoder that preempts one of them stalls both; at nice 10 the
// encoder takes the cores the rasteriser leaves idle between frames and still gets a tenth of a
// busy machine, so it never starves (the queues before it block the renderer instead).
#pragma once

namespace opendraw {

// Lowers the calling thread's scheduling priority to nice 10 (Linux: per thread). Best effort:
// where the system refuses, the thread keeps its priority.
void lower_this_threads_priority_for_encoding();

}  // namespace opendraw
