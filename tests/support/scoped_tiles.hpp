// The convolutions' im2col tile budget (nn/im2col.hpp: set_conv_tile_bytes) for one scope: a
// test that lowers it to reach the multi-tile paths on small images restores the previous
// budget however it leaves the scope (a failed ASSERT returns early, an exception unwinds), so
// the setting never leaks into the tests that run after it.
#pragma once
#include "hernav/nn/im2col.hpp"

namespace hernav::test {

class ScopedConvTileBytes {
 public:
  // `bytes` 0 keeps the budget as it is (the default), which the destructor then restores too.
  explicit ScopedConvTileBytes(long bytes) : previous_(nn::conv_tile_bytes()) {
    if (bytes > 0) nn::set_conv_tile_bytes(bytes);
  }
  ~ScopedConvTileBytes() { nn::set_conv_tile_bytes(previous_); }
  ScopedConvTileBytes(const ScopedConvTileBytes&) = delete;
  ScopedConvTileBytes& operator=(const ScopedConvTileBytes&) = delete;

 private:
  long previous_;
};

}  // namespace hernav::test
