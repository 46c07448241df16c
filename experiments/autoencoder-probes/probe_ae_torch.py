#!/usr/bin/env python3
"""The default preset's autoencoder (configs/default.yaml's ae.model) trained in PyTorch on a
hernav dataset, to try an architecture change before building it into hernav
(experiments/autoencoder-probes/README.md, "The three-channel last block").

    experiments/autoencoder-probes/probe_ae_torch.py DATASET/train.frames [--variant preset|output-conv]
        [--iterations 1500] [--threads 1] [--seed 1]

- preset: residual blocks as in hernav (nn/residual_block.hpp), the decoder ending on a block
  three channels wide, as table A.3 does.
- output-conv: the last two decoder blocks 16 wide, then a plain 3x3 convolution to RGB with no
  activation, so the picture is not drawn by three leaky-rectified channels.

Same training as hernav train-ae: per-channel normalisation, MSE, Adam 1e-3 on a half cosine to
1 %, gradients clipped to [-1, 1], batches of 32; 10 % of the frames held out. PSNR as in
ae_summary.json (pixels in [0, 1], reconstruction clipped) on up to 512 frames of each part.
Needs torch (python/requirements-compare.txt).
"""
import argparse
import math
import struct
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

HEADER_BYTES = 32  # magic, version, entry count, payload size, CRC-32, padding (nn/checkpoint.cpp)


def read_pixels(path):
    """The (N, H, W, 3) uint8 'pixels' entry of a hernav frame dataset (ae/frame_dataset.cpp)."""
    data = open(path, "rb").read()
    if data[:8] != b"HERNAVCK":
        raise SystemExit(f"{path}: not a hernav checkpoint container")
    (count,) = struct.unpack_from("<I", data, 12)
    at = HEADER_BYTES
    for _ in range(count):
        (name_size,) = struct.unpack_from("<I", data, at)
        name = data[at + 4:at + 4 + name_size].decode()
        at += 4 + name_size
        _dtype, rank = struct.unpack_from("<BB", data, at)
        at += 4
        shape = struct.unpack_from(f"<{rank}Q", data, at)
        at += 8 * rank
        (size,) = struct.unpack_from("<Q", data, at)
        at += 8
        if name == "pixels":
            return np.frombuffer(data, np.uint8, size, at).reshape(shape)
        at += size
    raise SystemExit(f"{path}: no 'pixels' entry; not a hernav frame dataset")


class Block(nn.Module):
    """a = LReLU(c1(x)); y = a + c3(LReLU(c2(a))), c1 carrying the stride."""

    def __init__(self, cin, cout, stride, transposed):
        super().__init__()
        if transposed:
            self.c1 = nn.ConvTranspose2d(cin, cout, 3, stride, 1, output_padding=stride - 1)
        else:
            self.c1 = nn.Conv2d(cin, cout, 3, stride, 1)
        self.c2 = nn.Conv2d(cout, cout, 3, 1, 1)
        self.c3 = nn.Conv2d(cout, cout, 3, 1, 1)

    def forward(self, x):
        a = F.leaky_relu(self.c1(x), 0.01)
        return a + self.c3(F.leaky_relu(self.c2(a), 0.01))


class Autoencoder(nn.Module):
    def __init__(self, decoder_widths, output_conv, latent=128, bottleneck=16, side=4):
        super().__init__()
        encoder_widths, strides = [8, 16, 32, 64, 64, 64], [2, 2, 2, 2, 1, 1]
        chans = [3] + encoder_widths
        self.encoder = nn.Sequential(*[Block(chans[i], chans[i + 1], strides[i], False) for i in range(6)])
        self.fc1 = nn.Linear(encoder_widths[-1] * side * side, latent)
        self.fc2 = nn.Linear(latent, bottleneck * side * side)
        chans = [bottleneck] + decoder_widths
        self.decoder = nn.Sequential(*[Block(chans[i], chans[i + 1], strides[i], True) for i in range(6)])
        self.output = nn.Conv2d(decoder_widths[-1], 3, 3, 1, 1) if output_conv else nn.Identity()
        self.shape = (bottleneck, side, side)

    def forward(self, x):
        z = self.fc1(self.encoder(x).flatten(1))
        y = F.leaky_relu(self.fc2(F.leaky_relu(z, 0.01)), 0.01).view(-1, *self.shape)
        return self.output(self.decoder(y))


VARIANTS = {
    "preset": ([64, 64, 32, 16, 8, 3], False),
    "output-conv": ([64, 64, 32, 16, 16, 16], True),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("frames", help="a hernav dataset's train.frames (64x64 frames)")
    ap.add_argument("--variant", choices=sorted(VARIANTS), default="preset")
    ap.add_argument("--iterations", type=int, default=1500)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    torch.manual_seed(a.seed)

    pixels = torch.from_numpy(read_pixels(a.frames).copy()).permute(0, 3, 1, 2).float() / 255
    if pixels.shape[2:] != (64, 64):
        raise SystemExit(f"{a.frames}: frames are {tuple(pixels.shape[2:])}, this probe is for 64x64")
    mean, std = pixels.mean((0, 2, 3), keepdim=True), pixels.std((0, 2, 3), keepdim=True)
    normalised = (pixels - mean) / std
    order = torch.randperm(len(pixels))
    held_out, train = order[:len(order) // 10], order[len(order) // 10:]

    model = Autoencoder(*VARIANTS[a.variant])
    adam = torch.optim.Adam(model.parameters(), 1e-3)
    cosine = torch.optim.lr_scheduler.LambdaLR(
        adam, lambda i: 0.01 + 0.99 * 0.5 * (1 + math.cos(math.pi * i / a.iterations)))

    def psnr(frames):
        frames = frames[:512]
        with torch.no_grad():
            out = torch.cat([model(normalised[frames[i:i + 64]]) for i in range(0, len(frames), 64)])
        mse = F.mse_loss((out * std + mean).clamp(0, 1), pixels[frames]).item()
        return 10 * math.log10(1 / mse)

    start = time.perf_counter()
    for it in range(1, a.iterations + 1):
        batch = normalised[train[torch.randint(len(train), (32,))]]
        adam.zero_grad()
        loss = F.mse_loss(model(batch), batch)
        loss.backward()
        torch.nn.utils.clip_grad_value_(model.parameters(), 1.0)
        adam.step()
        cosine.step()
        if it % 500 == 0 or it == a.iterations:
            print(f"{a.variant} iteration {it}: loss {loss.item():.4f}, PSNR train {psnr(train):.2f} dB, "
                  f"held out {psnr(held_out):.2f} dB, {time.perf_counter() - start:.0f} s", flush=True)


if __name__ == "__main__":
    main()
