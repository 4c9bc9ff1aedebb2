#!/usr/bin/env python3
"""Train botlab's small YOLO-style cone and block detector and export it to ONNX.

PyTorch is optional: nothing in the build or the tests needs it (Debian 12: python3-torch,
python3-numpy, python3-opencv). The exported graph is what OpenCV 4.6's dnn loads: opset 12, a
fixed input of 1x3xHxW (RGB, 0..1, the frame resized to W x W*9/16 and padded at the bottom with
grey), box decoding inside the graph. Output: 1 x N x (4 + C): cx, cy, w, h in input pixels,
then the C class scores (objectness x class probability).

  /usr/bin/python3 tools/train_detector.py --train DIR --val DIR --out src/vision/models/detector.onnx

DIR is a YOLO-format set (images/, labels/ with "class cx cy w h" normalised, classes.txt), e.g.
from build/bin/sim_camera_dataset.
"""
import argparse
import glob
import math
import os
import random
import time

import cv2
import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

STRIDE = 8


def conv(cin, cout, k=3, s=1):
    return nn.Sequential(nn.Conv2d(cin, cout, k, s, k // 2, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class Detector(nn.Module):
    """Backbone to stride 16 with a stride-8 head; one prediction per stride-8 cell."""

    def __init__(self, num_classes, width, height):
        super().__init__()
        self.nc = num_classes
        self.stem = nn.Sequential(conv(3, 16, 3, 2), conv(16, 24, 3, 2), conv(24, 24), conv(24, 40, 3, 2), conv(40, 40))
        self.down = nn.Sequential(conv(40, 64, 3, 2), conv(64, 64))
        self.fuse = nn.Sequential(conv(40 + 64, 64, 1), conv(64, 64))
        self.head = nn.Conv2d(64, 5 + num_classes, 1)
        gh, gw = height // STRIDE, width // STRIDE
        ys, xs = torch.meshgrid(torch.arange(gh, dtype=torch.float32), torch.arange(gw, dtype=torch.float32), indexing="ij")
        self.register_buffer("grid", torch.stack([xs, ys], 0).reshape(1, 2, gh * gw))
        with torch.no_grad():
            self.head.bias[4:] = -4.0  # start with few positives

    def raw(self, x):
        a = self.stem(x)
        b = self.down(a)
        b = F.interpolate(b, scale_factor=2.0, mode="nearest")
        return self.head(self.fuse(torch.cat([a, b], 1)))  # B x (5+C) x gh x gw

    @staticmethod
    def decode_boxes(p, grid):
        # p: B x 4 x N raw -> cx, cy, w, h in pixels
        xy = (grid + torch.sigmoid(p[:, 0:2]) * 2.0 - 0.5) * STRIDE
        wh = torch.exp(3.0 * torch.tanh(p[:, 2:4] / 3.0)) * (4.0 * STRIDE)  # bounded without Clip (OpenCV 4.6)
        return torch.cat([xy, wh], 1)

    def forward(self, x):
        r = self.raw(x)
        b, c, gh, gw = r.shape
        r = r.reshape(b, c, gh * gw)
        boxes = self.decode_boxes(r[:, 0:4], self.grid)
        scores = torch.sigmoid(r[:, 4:5]) * torch.sigmoid(r[:, 5:])
        return torch.cat([boxes, scores], 1).permute(0, 2, 1)  # B x N x (4+C)


def letterbox(img, width, height):
    h = int(round(width * img.shape[0] / img.shape[1]))
    out = np.full((height, width, 3), 114, np.uint8)
    out[:h] = cv2.resize(img, (width, h), interpolation=cv2.INTER_AREA)
    return out, width / img.shape[1], h / img.shape[0]


def load_set(d, width, height, limit=None):
    images, targets = [], []
    files = sorted(glob.glob(os.path.join(d, "images", "*.jpg")))[:limit]
    for f in files:
        img = cv2.imread(f)
        lb, sx, sy = letterbox(img, width, height)
        images.append(cv2.cvtColor(lb, cv2.COLOR_BGR2RGB))
        lab = os.path.join(d, "labels", os.path.splitext(os.path.basename(f))[0] + ".txt")
        t = []
        if os.path.exists(lab):
            for line in open(lab):
                v = line.split()
                if len(v) == 5:
                    c, cx, cy, w, h = int(v[0]), *map(float, v[1:])
                    W, H = img.shape[1], img.shape[0]
                    t.append([c, cx * W * sx, cy * H * sy, w * W * sx, h * H * sy])
        targets.append(np.array(t, np.float32).reshape(-1, 5))
    return np.stack(images), targets


def box_iou_cxcywh(a, b):
    ax0, ay0, ax1, ay1 = a[:, 0] - a[:, 2] / 2, a[:, 1] - a[:, 3] / 2, a[:, 0] + a[:, 2] / 2, a[:, 1] + a[:, 3] / 2
    bx0, by0, bx1, by1 = b[:, 0] - b[:, 2] / 2, b[:, 1] - b[:, 3] / 2, b[:, 0] + b[:, 2] / 2, b[:, 1] + b[:, 3] / 2
    iw = (torch.min(ax1, bx1) - torch.max(ax0, bx0)).clamp(min=0)
    ih = (torch.min(ay1, by1) - torch.max(ay0, by0)).clamp(min=0)
    inter = iw * ih
    union = a[:, 2] * a[:, 3] + b[:, 2] * b[:, 3] - inter + 1e-9
    # GIoU
    cw = torch.max(ax1, bx1) - torch.min(ax0, bx0)
    ch = torch.max(ay1, by1) - torch.min(ay0, by0)
    iou = inter / union
    return iou - (cw * ch - union) / (cw * ch + 1e-9)


def build_targets(targets, gw, gh, nc):
    """Each object is assigned to the cell of its centre and the two nearest neighbours."""
    bi, cells, boxes, cls = [], [], [], []
    for i, t in enumerate(targets):
        for c, cx, cy, w, h in t:
            gx, gy = cx / STRIDE, cy / STRIDE
            ix, iy = int(gx), int(gy)
            cand = [(ix, iy)]
            cand.append((ix - 1, iy) if gx - ix < 0.5 else (ix + 1, iy))
            cand.append((ix, iy - 1) if gy - iy < 0.5 else (ix, iy + 1))
            for x, y in cand:
                if 0 <= x < gw and 0 <= y < gh:
                    bi.append(i)
                    cells.append(y * gw + x)
                    boxes.append([cx, cy, w, h])
                    cls.append(int(c))
    return (torch.tensor(bi, dtype=torch.long), torch.tensor(cells, dtype=torch.long),
            torch.tensor(boxes, dtype=torch.float32).reshape(-1, 4), torch.tensor(cls, dtype=torch.long))


def loss_fn(model, x, targets):
    r = model.raw(x)
    b, c, gh, gw = r.shape
    r = r.reshape(b, c, gh * gw)
    bi, cells, tbox, tcls = build_targets(targets, gw, gh, model.nc)
    obj_t = torch.zeros(b, gh * gw)
    lbox = torch.tensor(0.0)
    lcls = torch.tensor(0.0)
    if len(bi):
        p = r[bi, :, cells]  # M x (5+C)
        pbox = Detector.decode_boxes(p[:, 0:4].unsqueeze(-1), model.grid[0, :, cells].T.unsqueeze(-1)).squeeze(-1)
        giou = box_iou_cxcywh(pbox, tbox)
        lbox = (1.0 - giou).mean()
        obj_t[bi, cells] = giou.detach().clamp(0.3, 1.0)
        onehot = F.one_hot(tcls, model.nc).float()
        lcls = F.binary_cross_entropy_with_logits(p[:, 5:], onehot)
    lobj = F.binary_cross_entropy_with_logits(r[:, 4], obj_t, reduction="sum") / max(1, len(bi))
    return 5.0 * lbox + 1.0 * lobj + 1.0 * lcls, (lbox.item(), lobj.item(), lcls.item())


def count_macs(model, width, height):
    """Multiply-accumulates of one forward pass (convolutions only; the rest is < 1 %)."""
    macs = [0]

    def hook(m, inp, out):
        k = m.kernel_size[0] * m.kernel_size[1] * (m.in_channels // m.groups)
        macs[0] += out.numel() * k

    hs = [m.register_forward_hook(hook) for m in model.modules() if isinstance(m, nn.Conv2d)]
    with torch.no_grad():
        model.eval()
        model(torch.zeros(1, 3, height, width))
    for h in hs:
        h.remove()
    return macs[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--train", required=True)
    ap.add_argument("--val")
    ap.add_argument("--out", required=True, help="ONNX file to write")
    ap.add_argument("--width", type=int, default=320)
    ap.add_argument("--height", type=int, default=192)
    ap.add_argument("--epochs", type=int, default=30)
    ap.add_argument("--minutes", type=float, default=25.0, help="stop after this much training time")
    ap.add_argument("--batch", type=int, default=32)
    ap.add_argument("--lr", type=float, default=3e-3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--limit", type=int, help="use only the first N training images")
    a = ap.parse_args()
    torch.manual_seed(a.seed)
    random.seed(a.seed)
    np.random.seed(a.seed)
    torch.set_num_threads(a.threads)
    classes = [l.strip() for l in open(os.path.join(a.train, "classes.txt")) if l.strip()]
    imgs, targets = load_set(a.train, a.width, a.height, a.limit)
    print(f"{len(imgs)} training images, {sum(len(t) for t in targets)} objects, classes {classes}", flush=True)
    model = Detector(len(classes), a.width, a.height)
    print(f"{sum(p.numel() for p in model.parameters())} parameters, "
          f"{count_macs(model, a.width, a.height) / 1e6:.1f} M multiply-accumulates per frame", flush=True)
    opt = torch.optim.AdamW(model.parameters(), lr=a.lr, weight_decay=1e-4)
    steps_per_epoch = math.ceil(len(imgs) / a.batch)
    total = a.epochs * steps_per_epoch
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=a.lr, total_steps=total, pct_start=0.1)
    start = time.time()
    step = 0
    for epoch in range(a.epochs):
        model.train()
        order = np.random.permutation(len(imgs))
        acc = np.zeros(3)
        for s in range(steps_per_epoch):
            idx = order[s * a.batch:(s + 1) * a.batch]
            batch = imgs[idx].copy()
            tg = [targets[i].copy() for i in idx]
            for j in range(len(idx)):  # horizontal flips, brightness
                if random.random() < 0.5:
                    batch[j] = batch[j][:, ::-1]
                    if len(tg[j]):
                        tg[j][:, 1] = a.width - tg[j][:, 1]
            x = torch.from_numpy(batch).permute(0, 3, 1, 2).float() / 255.0
            x = x * torch.empty(len(idx), 1, 1, 1).uniform_(0.8, 1.2)
            loss, parts = loss_fn(model, x.clamp(0, 1), tg)
            opt.zero_grad()
            loss.backward()
            opt.step()
            if step < total - 1:
                sched.step()
            step += 1
            acc += parts
        el = (time.time() - start) / 60
        print(f"epoch {epoch + 1}/{a.epochs} box {acc[0] / steps_per_epoch:.3f} obj {acc[1] / steps_per_epoch:.3f} "
              f"cls {acc[2] / steps_per_epoch:.3f}  {el:.1f} min", flush=True)
        if el > a.minutes:
            print("time budget reached", flush=True)
            break
    model.eval()
    dummy = torch.zeros(1, 3, a.height, a.width)
    torch.onnx.export(model, dummy, a.out, opset_version=12, input_names=["images"], output_names=["detections"],
                      do_constant_folding=True)
    print(f"wrote {a.out} ({os.path.getsize(a.out)} bytes)", flush=True)


if __name__ == "__main__":
    main()
