// botlab viewer: the robot, its map and its plans, live, over the MBot Bridge protocol
// (src/viewer/README.md). Plain JavaScript, no build step, no external files.
"use strict";

(() => {
  const REQUEST = 0, PUBLISH = 1, RESPONSE = 2, SUBSCRIBE = 3, ERROR = -98;
  const JSON_CHANNELS = ["SLAM_POSE", "TRUE_POSE", "MBOT_ODOMETRY", "CONTROLLER_PATH", "EXPLORATION_STATUS",
    "SLAM_STATUS", "MBOT_MOTOR_VEL", "MBOT_MOTOR_VEL_CMD", "MBOT_VEL", "MBOT_VEL_CMD", "PATH_REQUEST",
    "MBOT_CONE_ARRAY", "MBOT_APRILTAG_ARRAY"];
  const SLAM_MODES = { "-1": "invalid", 0: "mapping only", 1: "action only", 2: "localization only", 3: "full SLAM", 99: "idle" };
  const EXPLORE_STATES = ["initializing", "exploring the map", "returning home", "completed", "failed"];
  const EXPLORE_STATUS = ["in progress", "complete", "failed"];
  const TRAIL_MAX = 4000;
  const ROBOT_RADIUS = 0.1025;  // m, MBot Classic footprint

  const canvas = document.getElementById("view");
  const ctx = canvas.getContext("2d");
  const $ = (id) => document.getElementById(id);

  // ---- state ------------------------------------------------------------------------------------
  const state = {
    connected: false,
    map: null,            // {width, height, originX, originY, metersPerCell, cells: Int8Array, image, canvas}
    mapFrames: 0, mapSequence: 0, frontierCells: 0,
    poses: { SLAM_POSE: null, TRUE_POSE: null, MBOT_ODOMETRY: null },
    trails: { SLAM_POSE: [], TRUE_POSE: [], MBOT_ODOMETRY: [] },
    poseTime: { SLAM_POSE: 0, TRUE_POSE: 0, MBOT_ODOMETRY: 0 },
    lidar: null, particles: null, path: null, goal: null,
    latest: {},           // channel -> data (JSON channels)
    counts: {},           // channel -> messages since start
    errors: [],
    drive: { keys: new Set(), vx: 0, wz: 0, sending: false },
    view: { cx: 0, cy: 0, scale: 60, userMoved: false },
    layers: { map: true, frontiers: true, lidar: true, particles: true, trails: true, path: true },
    dirty: true,
    drawn: { robot: null, draws: 0 },
  };

  // ---- connections ------------------------------------------------------------------------------
  const wsUrl = () => (location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/";
  let control = null;  // JSON subscriptions and publishing

  function connectControl() {
    const ws = new WebSocket(wsUrl());
    ws.onopen = () => {
      control = ws;
      state.connected = true;
      for (const ch of JSON_CHANNELS) ws.send(JSON.stringify({ type: SUBSCRIBE, channel: ch }));
      updateConn();
    };
    ws.onmessage = (ev) => {
      let m;
      try { m = JSON.parse(ev.data); } catch (e) { return; }
      if (m.type === RESPONSE) onJson(m.channel, m.data);
      else if (m.type === ERROR) { state.errors.push(String(m.data)); if (state.errors.length > 20) state.errors.shift(); }
    };
    ws.onclose = () => {
      if (control === ws) control = null;
      state.connected = false;
      updateConn();
      setTimeout(connectControl, 1000);
    };
  }

  function connectBytes(channel, onBuffer) {
    const ws = new WebSocket(wsUrl());
    ws.binaryType = "arraybuffer";
    ws.onopen = () => ws.send(JSON.stringify({ type: SUBSCRIBE, channel, as_bytes: true }));
    ws.onmessage = (ev) => { if (ev.data instanceof ArrayBuffer) onBuffer(ev.data); };
    ws.onclose = () => setTimeout(() => connectBytes(channel, onBuffer), 1000);
  }

  function publish(channel, dtype, data) {
    if (!control || control.readyState !== WebSocket.OPEN) return false;
    control.send(JSON.stringify({ type: PUBLISH, channel, dtype, data }));
    return true;
  }

  function count(channel) { state.counts[channel] = (state.counts[channel] || 0) + 1; }

  function onJson(channel, data) {
    count(channel);
    state.latest[channel] = data;
    if (channel in state.poses) {
      const p = { x: data.x, y: data.y, theta: data.theta, utime: data.utime };
      state.poses[channel] = p;
      state.poseTime[channel] = performance.now();
      const trail = state.trails[channel];
      const last = trail[trail.length - 1];
      if (!last || Math.hypot(last.x - p.x, last.y - p.y) > 0.01) {
        trail.push({ x: p.x, y: p.y });
        if (trail.length > TRAIL_MAX) trail.splice(0, trail.length - TRAIL_MAX);
      }
    } else if (channel === "CONTROLLER_PATH") {
      state.path = data.path || [];
    } else if (channel === "PATH_REQUEST") {
      if (data.goal) state.goal = { x: data.goal.x, y: data.goal.y };
    }
    state.dirty = true;
  }

  // Map tiles arrive in order; decompression is asynchronous, so frames are chained.
  let tileChain = Promise.resolve();
  function onTiles(buffer) {
    tileChain = tileChain.then(() => LcmDecode.tileFrame(buffer)).then(applyTiles).catch((e) => state.errors.push("map: " + e));
  }

  function applyTiles(f) {
    if (!f) return;
    count("SLAM_MAP");
    let m = state.map;
    if (f.keyframe || !m || m.width !== f.width || m.height !== f.height) {
      if (!f.keyframe) return;  // a diff for a grid we do not have: wait for the next keyframe
      const c = document.createElement("canvas");
      c.width = f.width;
      c.height = f.height;
      const cx = c.getContext("2d");
      m = state.map = {
        width: f.width, height: f.height, originX: f.originX, originY: f.originY, metersPerCell: f.metersPerCell,
        cells: new Int8Array(f.width * f.height), frontier: new Uint8Array(f.width * f.height),
        canvas: c, ctx: cx, image: cx.createImageData(f.width, f.height),
      };
      state.frontierCells = 0;
      paintRect(m, 0, 0, f.width, f.height);
    }
    let x0 = m.width, y0 = m.height, x1 = 0, y1 = 0;
    for (const t of f.tiles) {
      const bx = t.tx * f.tileSize, by = t.ty * f.tileSize;
      for (let r = 0; r < t.h; ++r) m.cells.set(t.cells.subarray(r * t.w, (r + 1) * t.w), (by + r) * m.width + bx);
      x0 = Math.min(x0, bx); y0 = Math.min(y0, by); x1 = Math.max(x1, bx + t.w); y1 = Math.max(y1, by + t.h);
    }
    if (x1 > x0) paintRect(m, Math.max(0, x0 - 1), Math.max(0, y0 - 1), Math.min(m.width, x1 + 1), Math.min(m.height, y1 + 1));
    state.mapFrames += 1;
    state.mapSequence = f.sequence;
    if (!state.view.userMoved) fitView();
    state.dirty = true;
  }

  // Grid cell (x, y) is image pixel (x, height-1-y): world y points up.
  function paintRect(m, x0, y0, x1, y1) {
    const { width, height, cells, frontier } = m;
    const px = m.image.data;
    for (let y = y0; y < y1; ++y) {
      for (let x = x0; x < x1; ++x) {
        const i = y * width + x;
        const v = cells[i];
        let fr = 0;
        if (v < 0) {
          if ((x > 0 && cells[i - 1] === 0) || (x + 1 < width && cells[i + 1] === 0) ||
              (y > 0 && cells[i - width] === 0) || (y + 1 < height && cells[i + width] === 0)) fr = 1;
        }
        state.frontierCells += fr - frontier[i];
        frontier[i] = fr;
        const o = ((height - 1 - y) * width + x) * 4;
        if (fr && state.layers.frontiers) {
          px[o] = 40; px[o + 1] = 200; px[o + 2] = 230;
        } else {
          const g = v === 0 ? 96 : Math.max(0, Math.min(255, 128 - v));
          px[o] = g; px[o + 1] = g; px[o + 2] = v === 0 ? 110 : g;
        }
        px[o + 3] = 255;
      }
    }
    m.ctx.putImageData(m.image, 0, 0, x0, height - y1, x1 - x0, y1 - y0);
  }

  // ---- view -------------------------------------------------------------------------------------
  function size() {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(r.width * dpr)), h = Math.max(1, Math.round(r.height * dpr));
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; state.dirty = true; }
    return { w: r.width, h: r.height, dpr };
  }
  function worldToScreen(x, y) {
    const { w, h } = size();
    const v = state.view;
    return [w / 2 + (x - v.cx) * v.scale, h / 2 - (y - v.cy) * v.scale];
  }
  function screenToWorld(sx, sy) {
    const { w, h } = size();
    const v = state.view;
    return [v.cx + (sx - w / 2) / v.scale, v.cy - (sy - h / 2) / v.scale];
  }
  function fitView() {
    const m = state.map;
    if (!m) return;
    // The bounding box of the known cells (a SLAM grid is mostly unknown), else the whole grid.
    let x0 = m.width, y0 = m.height, x1 = -1, y1 = -1;
    for (let y = 0; y < m.height; ++y) {
      const row = y * m.width;
      for (let x = 0; x < m.width; ++x) {
        if (m.cells[row + x] !== 0) { if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y; }
      }
    }
    if (x1 < 0) { x0 = 0; y0 = 0; x1 = m.width - 1; y1 = m.height - 1; }
    const { w, h } = size();
    const ww = (x1 - x0 + 1) * m.metersPerCell, wh = (y1 - y0 + 1) * m.metersPerCell;
    state.view.cx = m.originX + (x0 + x1 + 1) / 2 * m.metersPerCell;
    state.view.cy = m.originY + (y0 + y1 + 1) / 2 * m.metersPerCell;
    state.view.scale = Math.max(1, Math.min(w / (ww * 1.1), h / (wh * 1.1)));
    state.dirty = true;
  }

  // The pose to draw the robot and its scan at: SLAM, else truth, else odometry (the freshest
  // of them within 3 s, else whichever there is).
  function bestSource() {
    const now = performance.now();
    for (const ch of ["SLAM_POSE", "TRUE_POSE", "MBOT_ODOMETRY"]) {
      if (state.poses[ch] && now - state.poseTime[ch] < 3000) return ch;
    }
    return ["SLAM_POSE", "TRUE_POSE", "MBOT_ODOMETRY"].find((ch) => state.poses[ch]) || null;
  }
  function bestPose() {
    const ch = bestSource();
    return ch ? state.poses[ch] : null;
  }

  // ---- drawing ----------------------------------------------------------------------------------
  const COLORS = { SLAM_POSE: "rgb(224,64,200)", TRUE_POSE: "rgb(64,208,96)", MBOT_ODOMETRY: "rgb(74,160,255)" };

  function draw() {
    const { w, h, dpr } = size();
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = "#101114";
    ctx.fillRect(0, 0, w, h);
    if (state.view.follow) {
      const p = bestPose();
      if (p) { state.view.cx = p.x; state.view.cy = p.y; }
    }
    const s = state.view.scale;
    const m = state.map;
    if (m && state.layers.map) {
      const [sx, sy] = worldToScreen(m.originX, m.originY + m.height * m.metersPerCell);
      ctx.imageSmoothingEnabled = false;
      ctx.drawImage(m.canvas, sx, sy, m.width * m.metersPerCell * s, m.height * m.metersPerCell * s);
    }
    drawGrid(w, h);
    if (state.layers.trails) {
      for (const ch of ["MBOT_ODOMETRY", "TRUE_POSE", "SLAM_POSE"]) polyline(state.trails[ch], COLORS[ch], 1.5);
    }
    if (state.layers.path && state.path && state.path.length) {
      polyline(state.path, "rgb(255,160,40)", 2.5);
      ctx.fillStyle = "rgb(255,160,40)";
      for (const p of state.path) { const [x, y] = worldToScreen(p.x, p.y); ctx.fillRect(x - 2, y - 2, 4, 4); }
    }
    if (state.goal) {
      const [x, y] = worldToScreen(state.goal.x, state.goal.y);
      ctx.strokeStyle = "rgb(255,230,60)"; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(x - 7, y - 7); ctx.lineTo(x + 7, y + 7); ctx.moveTo(x + 7, y - 7); ctx.lineTo(x - 7, y + 7); ctx.stroke();
    }
    const pose = bestPose();
    if (state.layers.particles && state.particles) {
      const P = state.particles;
      ctx.fillStyle = "rgba(255,80,80,0.8)";
      const step = Math.max(1, Math.floor(P.n / 3000));
      for (let i = 0; i < P.n; i += step) { const [x, y] = worldToScreen(P.x[i], P.y[i]); ctx.fillRect(x - 1, y - 1, 2, 2); }
    }
    if (state.layers.lidar && state.lidar && pose) {
      const L = state.lidar;
      ctx.fillStyle = "rgb(255,60,60)";
      ctx.strokeStyle = "rgba(255,90,90,0.18)";
      ctx.lineWidth = 1;
      const [ox, oy] = worldToScreen(pose.x, pose.y);
      ctx.beginPath();
      for (let i = 0; i < L.ranges.length; ++i) {
        const r = L.ranges[i];
        if (!(r > 0.05)) continue;
        const a = pose.theta + L.thetas[i];
        const [x, y] = worldToScreen(pose.x + r * Math.cos(a), pose.y + r * Math.sin(a));
        ctx.moveTo(ox, oy); ctx.lineTo(x, y);
        ctx.fillRect(x - 1.5, y - 1.5, 3, 3);
      }
      ctx.stroke();
    }
    drawDetections(pose);
    for (const ch of ["MBOT_ODOMETRY", "TRUE_POSE"]) {
      const p = state.poses[ch];
      if (p && p !== pose) robot(p, COLORS[ch], false);
    }
    if (pose) {
      robot(pose, COLORS[bestSource()], true);
      state.drawn.robot = { x: pose.x, y: pose.y, theta: pose.theta };
    }
    scaleBar(w, h);
    state.drawn.draws += 1;
  }

  function polyline(points, color, width) {
    if (!points || points.length < 2) return;
    ctx.strokeStyle = color; ctx.lineWidth = width;
    ctx.beginPath();
    points.forEach((p, i) => { const [x, y] = worldToScreen(p.x, p.y); if (i) ctx.lineTo(x, y); else ctx.moveTo(x, y); });
    ctx.stroke();
  }

  function robot(p, color, filled) {
    const [x, y] = worldToScreen(p.x, p.y);
    const r = Math.max(7, ROBOT_RADIUS * state.view.scale);
    ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI);
    if (filled) { ctx.fillStyle = color; ctx.fill(); ctx.strokeStyle = "#fff"; ctx.lineWidth = 1; ctx.stroke(); }
    else { ctx.strokeStyle = color; ctx.lineWidth = 2; ctx.stroke(); }
    ctx.strokeStyle = filled ? "#fff" : color; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(x + r * Math.cos(p.theta), y - r * Math.sin(p.theta)); ctx.stroke();
  }

  // Cones and tags are in the camera frame, in millimetres: z forward, x to the right.
  function drawDetections(pose) {
    if (!pose) return;
    const colors = { blue_cone: "#3a7bff", green_cone: "#3ad060", pink_cone: "#ff70c0", red_cone: "#ff3030", yellow_cone: "#ffe030" };
    const place = (d) => {
      const f = d.pose.z / 1000, l = -d.pose.x / 1000, c = Math.cos(pose.theta), s = Math.sin(pose.theta);
      return worldToScreen(pose.x + c * f - s * l, pose.y + s * f + c * l);
    };
    const cones = state.latest.MBOT_CONE_ARRAY;
    if (cones && cones.detections) {
      for (const d of cones.detections) {
        const [x, y] = place(d);
        ctx.fillStyle = colors[d.name] || "#fff";
        ctx.beginPath(); ctx.moveTo(x, y - 7); ctx.lineTo(x + 6, y + 5); ctx.lineTo(x - 6, y + 5); ctx.closePath(); ctx.fill();
      }
    }
    const tags = state.latest.MBOT_APRILTAG_ARRAY;
    if (tags && tags.detections) {
      ctx.font = "11px sans-serif";
      for (const d of tags.detections) {
        const [x, y] = place(d);
        ctx.fillStyle = "#fff"; ctx.fillRect(x - 5, y - 5, 10, 10);
        ctx.fillStyle = "#000"; ctx.fillText(String(d.tag_id), x + 7, y + 4);
      }
    }
  }

  function niceStep(target) {
    const p = Math.pow(10, Math.floor(Math.log10(target)));
    for (const k of [1, 2, 5, 10]) if (k * p >= target) return k * p;
    return 10 * p;
  }

  function drawGrid(w, h) {
    const step = niceStep(80 / state.view.scale);
    const [wx0, wy1] = screenToWorld(0, 0), [wx1, wy0] = screenToWorld(w, h);
    ctx.strokeStyle = "rgba(255,255,255,0.06)"; ctx.lineWidth = 1;
    ctx.beginPath();
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1; x += step) { const [sx] = worldToScreen(x, 0); ctx.moveTo(sx, 0); ctx.lineTo(sx, h); }
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1; y += step) { const [, sy] = worldToScreen(0, y); ctx.moveTo(0, sy); ctx.lineTo(w, sy); }
    ctx.stroke();
  }

  function scaleBar(w, h) {
    const meters = niceStep(120 / state.view.scale);
    const px = meters * state.view.scale;
    const x = 16, y = h - 18;
    ctx.fillStyle = "rgba(0,0,0,0.55)"; ctx.fillRect(x - 6, y - 20, px + 70, 30);
    ctx.strokeStyle = "#fff"; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(x, y - 5); ctx.lineTo(x, y); ctx.lineTo(x + px, y); ctx.lineTo(x + px, y - 5); ctx.stroke();
    ctx.fillStyle = "#fff"; ctx.font = "12px sans-serif";
    ctx.fillText(meters >= 1 ? meters + " m" : Math.round(meters * 100) + " cm", x + px + 8, y + 1);
  }

  // ---- panel ------------------------------------------------------------------------------------
  const fmt = (v, d = 2) => (typeof v === "number" && isFinite(v) ? v.toFixed(d) : "–");
  function updateConn() {
    const el = $("conn");
    el.textContent = state.connected ? "live" : "offline";
    el.className = state.connected ? "ok" : "bad";
  }
  let lastCounts = {}, lastRateTime = performance.now();
  function updatePanel() {
    for (const [ch, id] of [["SLAM_POSE", "slam"], ["TRUE_POSE", "true"], ["MBOT_ODOMETRY", "odom"]]) {
      const p = state.poses[ch];
      $(id + "-x").textContent = p ? fmt(p.x) : "–";
      $(id + "-y").textContent = p ? fmt(p.y) : "–";
      $(id + "-t").textContent = p ? fmt(p.theta * 180 / Math.PI, 1) : "–";
    }
    const st = state.latest.SLAM_STATUS;
    $("slam-status").textContent = st ? "mode: " + (SLAM_MODES[st.slam_mode] || st.slam_mode) + (st.map_path ? ", map " + st.map_path : "") : "no SLAM_STATUS";
    const m = state.map;
    $("map-info").textContent = m ? `map ${m.width}×${m.height} at ${fmt(m.metersPerCell, 3)} m, update ${state.mapSequence}` : "no map";
    $("particle-info").textContent = state.particles ? state.particles.n + " particles" : "";
    const ex = state.latest.EXPLORATION_STATUS;
    $("explore-status").textContent = ex ? (EXPLORE_STATES[ex.state] || ex.state) + ", " + (EXPLORE_STATUS[ex.status] || ex.status) : "no EXPLORATION_STATUS";
    $("frontier-info").textContent = m ? state.frontierCells + " frontier cells" : "";
    const mv = state.latest.MBOT_MOTOR_VEL, mc = state.latest.MBOT_MOTOR_VEL_CMD;
    $("wl").textContent = mv ? fmt(mv.velocity[0]) : "–"; $("wr").textContent = mv ? fmt(mv.velocity[1]) : "–";
    $("wlc").textContent = mc ? fmt(mc.velocity[0]) : "–"; $("wrc").textContent = mc ? fmt(mc.velocity[1]) : "–";
    const v = state.latest.MBOT_VEL, vc = state.latest.MBOT_VEL_CMD;
    $("vx").textContent = v ? fmt(v.vx) : "–"; $("wz").textContent = v ? fmt(v.wz) : "–";
    $("vxc").textContent = vc ? fmt(vc.vx) : "–"; $("wzc").textContent = vc ? fmt(vc.wz) : "–";
    const now = performance.now(), dt = (now - lastRateTime) / 1000;
    if (dt >= 1) {
      const lines = Object.keys(state.counts).sort().map((ch) => ch.padEnd(20) + ((state.counts[ch] - (lastCounts[ch] || 0)) / dt).toFixed(1).padStart(7) + " Hz");
      $("rates").textContent = lines.join("\n") || "nothing yet";
      lastCounts = Object.assign({}, state.counts);
      lastRateTime = now;
    }
  }

  // ---- controls ---------------------------------------------------------------------------------
  let drag = null;
  canvas.addEventListener("mousedown", (e) => { drag = { x: e.offsetX, y: e.offsetY, cx: state.view.cx, cy: state.view.cy, moved: false }; canvas.focus(); });
  canvas.addEventListener("mousemove", (e) => {
    if (!drag) return;
    const dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 4) drag.moved = true;
    if (drag.moved) {
      state.view.cx = drag.cx - dx / state.view.scale;
      state.view.cy = drag.cy + dy / state.view.scale;
      state.view.userMoved = true;
      state.dirty = true;
    }
  });
  window.addEventListener("mouseup", (e) => {
    if (!drag) return;
    const wasClick = !drag.moved && e.target === canvas;
    drag = null;
    if (!wasClick) return;
    const [x, y] = screenToWorld(e.offsetX, e.offsetY);
    state.goal = { x, y };
    publish("PATH_REQUEST", "planner_request_t", { goal: { x, y, theta: 0 }, require_plan: true });
    state.dirty = true;
  });
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    const [wx, wy] = screenToWorld(e.offsetX, e.offsetY);
    const k = Math.exp(-e.deltaY * 0.0015);
    state.view.scale = Math.max(0.5, Math.min(2000, state.view.scale * k));
    const [nx, ny] = screenToWorld(e.offsetX, e.offsetY);
    state.view.cx += wx - nx; state.view.cy += wy - ny;
    state.view.userMoved = true;
    state.dirty = true;
  }, { passive: false });
  $("fit").onclick = () => { state.view.userMoved = false; fitView(); };
  $("follow").onchange = (e) => { state.view.follow = e.target.checked; state.dirty = true; };
  for (const el of document.querySelectorAll("[data-layer]")) {
    el.onchange = () => {
      state.layers[el.dataset.layer] = el.checked;
      if (el.dataset.layer === "frontiers" && state.map) paintRect(state.map, 0, 0, state.map.width, state.map.height);
      state.dirty = true;
    };
  }
  for (const b of document.querySelectorAll("[data-mode]")) {
    b.onclick = () => publish("MBOT_SYSTEM_RESET", "mbot_slam_reset_t", {
      slam_mode: Number(b.dataset.mode), slam_map_location: $("map-path").value, retain_pose: $("retain-pose").checked,
    });
  }
  $("speed").oninput = (e) => { $("speed-v").textContent = Number(e.target.value).toFixed(2); };

  // Keyboard driving: a command every 100 ms while a key is held; the server stops the robot if
  // these stop coming (dead man), and the page sends a stop on release, blur or leaving.
  const KEYS = { w: [1, 0], arrowup: [1, 0], s: [-1, 0], arrowdown: [-1, 0], a: [0, 1], arrowleft: [0, 1], d: [0, -1], arrowright: [0, -1] };
  function driveCommand() {
    let f = 0, t = 0;
    for (const k of state.drive.keys) { f += KEYS[k][0]; t += KEYS[k][1]; }
    const speed = Number($("speed").value);
    return { vx: Math.sign(f) * speed, wz: Math.sign(t) * speed * 6 };
  }
  function sendDrive() {
    const c = driveCommand();
    state.drive.vx = c.vx; state.drive.wz = c.wz;
    publish("MBOT_VEL_CMD", "twist2D_t", { vx: c.vx, vy: 0, wz: c.wz });
    $("drive-state").textContent = state.drive.keys.size ? `driving vx ${c.vx.toFixed(2)} wz ${c.wz.toFixed(2)}` : "stopped";
  }
  function stopDriving() {
    const was = state.drive.keys.size > 0 || state.drive.sending;
    state.drive.keys.clear();
    state.drive.sending = false;
    if (was) sendDrive();
  }
  window.addEventListener("keydown", (e) => {
    if (e.target && e.target.tagName === "INPUT" && e.target.type !== "checkbox" && e.target.type !== "range") return;
    const k = e.key.toLowerCase();
    if (k === " ") { stopDriving(); e.preventDefault(); return; }
    if (!(k in KEYS)) return;
    e.preventDefault();
    if (!state.drive.keys.has(k)) { state.drive.keys.add(k); state.drive.sending = true; sendDrive(); }
  });
  window.addEventListener("keyup", (e) => {
    const k = e.key.toLowerCase();
    if (!state.drive.keys.delete(k)) return;
    sendDrive();  // the remaining keys, or a stop
    if (!state.drive.keys.size) state.drive.sending = false;
  });
  setInterval(() => { if (state.drive.keys.size) sendDrive(); }, 100);
  window.addEventListener("blur", stopDriving);
  document.addEventListener("visibilitychange", () => { if (document.hidden) stopDriving(); });
  window.addEventListener("pagehide", stopDriving);

  // Save the map: the .map text format (header "origin_x origin_y width height meters_per_cell",
  // then rows y = 0 up, x fastest), or the picture.
  function download(name, blob) {
    const a = document.createElement("a");
    a.href = URL.createObjectURL(blob);
    a.download = name;
    document.body.appendChild(a); a.click(); a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 5000);
  }
  function mapText() {
    const m = state.map;
    if (!m) return null;
    const rows = [`${m.originX} ${m.originY} ${m.width} ${m.height} ${m.metersPerCell}`];
    for (let y = 0; y < m.height; ++y) rows.push(Array.from(m.cells.subarray(y * m.width, (y + 1) * m.width)).join(" "));
    return rows.join("\n") + "\n";
  }
  $("save-map").onclick = () => { const t = mapText(); if (t) download("slam_map.map", new Blob([t], { type: "text/plain" })); };
  $("save-png").onclick = () => { if (state.map) state.map.canvas.toBlob((b) => download("slam_map.png", b)); };

  // ---- start ------------------------------------------------------------------------------------
  window.addEventListener("resize", () => { state.dirty = true; });
  function frame() {
    if (state.dirty) { state.dirty = false; draw(); }
    requestAnimationFrame(frame);
  }
  setInterval(() => { if (state.dirty) { state.dirty = false; draw(); } }, 100);  // when frames are throttled
  setInterval(updatePanel, 250);
  setInterval(() => { state.dirty = true; }, 1000);  // pose freshness changes with time
  connectControl();
  connectBytes("BOTLAB_MAP_TILES", onTiles);
  connectBytes("LIDAR", (b) => { const s = LcmDecode.lidar(b); if (s) { count("LIDAR"); state.lidar = s; state.dirty = true; } });
  connectBytes("SLAM_PARTICLES", (b) => { const p = LcmDecode.particles(b); if (p) { count("SLAM_PARTICLES"); state.particles = p; state.dirty = true; } });
  requestAnimationFrame(frame);

  // For tests and the console.
  function worldToPage(x, y) {
    const r = canvas.getBoundingClientRect();
    const [sx, sy] = worldToScreen(x, y);
    return [r.left + sx, r.top + sy];
  }
  window.botlab = { state, worldToScreen, worldToPage, screenToWorld, fitView, mapText, publish };
})();
