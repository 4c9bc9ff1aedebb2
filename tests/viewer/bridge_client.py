#!/usr/bin/env python3
"""A client of the MBot Bridge protocol, written from its description (docs/protocol.md), with
Debian's python3-websockets only. Against a running botlab_viewer on PORT it:
  1. REQUESTs the latest SLAM_POSE (integer message types, as described),
  2. SUBSCRIBEs to LIDAR and takes one message,
  3. REQUESTs SLAM_POSE as_bytes, as upstream's Python API does (type names), and checks the
     raw LCM message's fingerprint and x,
  4. PUBLISHes MBOT_VEL_CMD with vx = 0.321, then a stop.
Prints one JSON line with what it saw; exits 0 when every step worked, 1 otherwise.
Usage: bridge_client.py PORT [TIMEOUT_S]"""
import asyncio
import json
import struct
import sys
import time

import websockets

REQUEST, PUBLISH, RESPONSE, SUBSCRIBE, ERROR = 0, 1, 2, 3, -98
POSE2D_FINGERPRINT = 0x1F317AF1246276AC


async def until_response(ws, request, deadline):
    """Sends `request` until the answer is a RESPONSE (the robot may not have published yet)."""
    while time.monotonic() < deadline:
        await ws.send(json.dumps(request))
        reply = await asyncio.wait_for(ws.recv(), timeout=max(0.1, deadline - time.monotonic()))
        if isinstance(reply, bytes):
            return reply
        msg = json.loads(reply)
        if msg["type"] in (RESPONSE, "response"):
            return msg
        await asyncio.sleep(0.05)  # poll interval
    raise TimeoutError(f"no RESPONSE to {request}")


async def main(port, timeout_s):
    deadline = time.monotonic() + timeout_s
    seen = {}
    uri = f"ws://127.0.0.1:{port}/"
    async with websockets.connect(uri, open_timeout=timeout_s) as ws:
        pose = await until_response(ws, {"type": REQUEST, "channel": "SLAM_POSE", "dtype": "pose2D_t"}, deadline)
        assert pose["channel"] == "SLAM_POSE" and pose["dtype"] == "pose2D_t", pose
        seen["pose"] = [pose["data"]["x"], pose["data"]["y"], pose["data"]["theta"]]

        await ws.send(json.dumps({"type": SUBSCRIBE, "channel": "LIDAR"}))
        while "lidar_rays" not in seen:
            msg = json.loads(await asyncio.wait_for(ws.recv(), timeout=max(0.1, deadline - time.monotonic())))
            if msg.get("type") == RESPONSE and msg.get("channel") == "LIDAR":
                assert msg["dtype"] == "lidar_t", msg
                assert len(msg["data"]["ranges"]) == msg["data"]["num_ranges"], msg
                seen["lidar_rays"] = msg["data"]["num_ranges"]

    # Upstream's Python API: one connection per request, type names, raw bytes.
    async with websockets.connect(uri, open_timeout=timeout_s) as ws:
        raw = await until_response(ws, {"type": "request", "channel": "SLAM_POSE", "as_bytes": True}, deadline)
        assert isinstance(raw, bytes) and len(raw) == 8 + 8 + 12, raw
        fingerprint, _, x, y, theta = struct.unpack(">Qqfff", raw)
        assert fingerprint == POSE2D_FINGERPRINT, hex(fingerprint)
        seen["pose_bytes_x"] = x

    async with websockets.connect(uri, open_timeout=timeout_s) as ws:
        for vx in (0.321, 0.0):
            await ws.send(json.dumps({"type": PUBLISH, "channel": "MBOT_VEL_CMD", "dtype": "twist2D_t",
                                      "data": {"vx": vx, "vy": 0.0, "wz": 0.0}}))
        await ws.send(json.dumps({"type": REQUEST, "channel": "HOSTNAME"}))  # a round trip: both were taken
        await asyncio.wait_for(ws.recv(), timeout=max(0.1, deadline - time.monotonic()))
    seen["published"] = True
    return seen


if __name__ == "__main__":
    port = int(sys.argv[1])
    timeout_s = float(sys.argv[2]) if len(sys.argv) > 2 else 20.0
    try:
        result = asyncio.run(main(port, timeout_s))
    except Exception as e:  # report any failure as one line
        print(json.dumps({"error": f"{type(e).__name__}: {e}"}))
        sys.exit(1)
    print(json.dumps(result))
