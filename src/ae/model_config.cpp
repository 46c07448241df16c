#include "hernav/ae/model_config.hpp"

#include <cmath>

namespace hernav::ae {
namespace {

int product(const std::vector<int>& v) {
  int p = 1;
  for (const int x : v) p *= x;
  return p;
}

}  // namespace

std::vector<int> ModelConfig::ints(const std::vector<double>& list) const {
  std::vector<int> out;
  for (const double x : list) {
    if (x != std::round(x)) fail("ae.model: expected whole numbers, got ", x);
    out.push_back(static_cast<int>(x));
  }
  return out;
}

int ModelConfig::side() const { return resolution / product(ints(encoder_strides)); }

void ModelConfig::validate(const char* where) const {
  const auto ew = ints(encoder_widths), es = ints(encoder_strides);
  const auto dw = ints(decoder_widths), ds = ints(decoder_strides);
  if (ew.empty() || dw.empty()) fail(where, ": encoder_widths and decoder_widths need at least one block");
  if (ew.size() != es.size())
    fail(where, ": encoder_widths has ", ew.size(), " blocks but encoder_strides ", es.size());
  if (dw.size() != ds.size())
    fail(where, ": decoder_widths has ", dw.size(), " blocks but decoder_strides ", ds.size());
  if (resolution % product(es) != 0)
    fail(where, ": resolution ", resolution, " is not divisible by the encoder's total stride ", product(es));
  if (product(ds) != product(es))
    fail(where, ": the decoder upsamples by ", product(ds), " but the encoder downsamples by ", product(es),
         "; the reconstruction would not match the input");
  if (dw.back() != channels)
    fail(where, ": the last decoder width must equal channels (", channels, "), got ", dw.back());
}

}  // namespace hernav::ae
