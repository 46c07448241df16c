// Subnormal floats flushed to zero (x86: the FTZ and DAZ bits of MXCSR; ARM64: FPCR.FZ).
//
// Why: late in training, gradients through saturated LSTM gates, Adam's second moments and tiny
// weights drift into the subnormal range (below 1.2e-38), and x86 cores take a ~100-cycle
// micro-code assist for every operation on one. Measured on the thesis preset: updates fell from
// 112/s to 47/s by episode 1,000 and kept falling; with subnormals flushed the same checkpoint
// trains at 112/s again (docs/nn.md). Nothing in hernav needs numbers that small.
#pragma once

namespace hernav {

// Sets the mode on the calling thread and on OpenMP's worker threads; threads started later
// inherit it from the thread that starts them. hernav's main() and every test program call it
// first, so the binary and the tests compute alike.
void flush_subnormals_to_zero();

}  // namespace hernav
