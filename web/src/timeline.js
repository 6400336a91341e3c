// The plan in time: where the arm is and which of the six steps runs at any moment.
// With a time-parameterised trajectory from the server (plan.trajectory, the compact form: each
// segment of the cycle with its thinned joint waypoints and the time the arm passes each, blends
// at the via points included) it samples that wherever the page asks; otherwise it moves in joint
// space between the keyframe motions (CONTRACT §4), each move timed from the axis speed limits
// with a quintic time law (a preview: a plan's own timing comes with its trajectory), starting
// and ending at the robot's home. The robot's home, axis speeds and speed fraction come from the
// server (GET …/robot).

export const STEPS = ['approach', 'descend', 'grasp', 'lift', 'transfer', 'release'];
const DWELL = 0.5;      // [s] the gripper closing or opening
const MIN_MOVE = 0.2;   // [s]

const smooth = (s) => s * s * s * (10 + s * (-15 + 6 * s));  // quintic: zero speed and acceleration at both ends

function moveTime(a, b, robot) {
  let t = 0;
  for (let i = 0; i < a.length; ++i) {
    t = Math.max(t, (1.875 * Math.abs(b[i] - a[i])) / (robot.speed * robot.axes[i].max_speed_deg_s));
  }
  return t;
}

function lerpJoints(a, b, s) {
  return a.map((x, i) => x + (b[i] - x) * s);
}

// Segments: {start, duration, from, to, motion (index into plan.motions or -1), placement}
function keyframeSegments(plan, robot) {
  const home = robot.home_deg;
  const segs = [];
  let t = 0;
  let prev = home;
  plan.motions.forEach((m, k) => {
    const dwell = m.step === 'grasp' || m.step === 'release';
    const d = Math.max(dwell ? DWELL : MIN_MOVE, moveTime(prev, m.joints_deg, robot));
    segs.push({ start: t, duration: d, from: prev, to: m.joints_deg, motion: k, placement: Math.floor(k / 6) });
    t += d;
    prev = m.joints_deg;
  });
  if (plan.motions.length) {
    const d = Math.max(MIN_MOVE, moveTime(prev, home, robot));
    segs.push({ start: t, duration: d, from: prev, to: home, motion: -1, placement: -1 });
    t += d;
  }
  return { segs, duration: t };
}

// Joints [deg] of a server segment at time t: each joint the cubic in time through the waypoints
// around t and their speeds (the server keeps enough of them that this stays within 0.035° of the
// timed path).
function alongPath(seg, t) {
  const q = seg.q, v = seg.qd, n = seg.t.length;
  if (n <= 1 || seg.duration <= 0) return q.slice(q.length - 6);
  t = Math.min(seg.t[n - 1], Math.max(seg.t[0], t));
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (seg.t[mid] <= t) lo = mid; else hi = mid;
  }
  const h = seg.t[hi] - seg.t[lo];
  const u = h > 0 ? (t - seg.t[lo]) / h : 1;
  const u2 = u * u, u3 = u2 * u;
  const h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  const out = new Array(6);
  for (let j = 0; j < 6; ++j) {
    out[j] = h00 * q[lo * 6 + j] + h10 * h * v[lo * 6 + j] + h01 * q[hi * 6 + j] + h11 * h * v[hi * 6 + j];
  }
  return out;
}

const KIND_TO_STEP = { approach: 0, descend: 1, grasp: 2, lift: 3, transfer: 4, place: 4, release: 5, retreat: 5 };

// `robot`: the server's robot description (home_deg, axes[].max_speed_deg_s, speed).
export function buildTimeline(plan, robot) {
  const placements = plan.placements || [];
  const index = new Map(placements.map((p, i) => [p.object, i]));
  const traj = plan.trajectory;
  let segs, duration, fromTrajectory = false;
  // attach[i] / detach[i]: when placement i's object leaves its support and lands.
  const attach = new Array(placements.length).fill(Infinity);
  const detach = new Array(placements.length).fill(Infinity);
  if (traj && traj.form === 'segments' && traj.time_law === 'hermite_in_time' && Array.isArray(traj.segments) &&
      traj.segments.length) {
    fromTrajectory = true;
    duration = traj.duration_s;
    let jaw = 0;  // [m] the jaws' opening, given where it changes (0: not given)
    segs = traj.segments.map((s) => {
      if (typeof s.jaw_opening_m === 'number') jaw = s.jaw_opening_m;
      const placement = index.has(s.object) ? index.get(s.object) : -1;
      const step = KIND_TO_STEP[s.kind];
      // `arrives`: the segment ends where its keyframe motion is (the transfer's via point and the
      // retreat are on the way to and from it, not at it).
      return { start: s.start_s, duration: s.duration_s, kind: s.kind, placement,
               motion: placement >= 0 && step !== undefined ? placement * 6 + step : -1,
               arrives: s.kind !== 'transfer' && s.kind !== 'retreat',
               t: s.t, q: s.q_deg, qd: s.qd_deg_s, blend: s.blend_m || 0, jaw };
    });
    for (const s of segs) {
      if (s.placement < 0) continue;
      if (s.kind === 'grasp') attach[s.placement] = s.start + s.duration;
      if (s.kind === 'release') detach[s.placement] = s.start;
    }
  } else {
    ({ segs, duration } = keyframeSegments(plan, robot));
    for (const s of segs) {
      if (s.motion < 0) continue;
      const step = plan.motions[s.motion].step;
      if (step === 'grasp') attach[s.placement] = s.start + s.duration;
      if (step === 'transfer') detach[s.placement] = s.start + s.duration;
    }
  }

  // When the arm reaches each motion (the end of the last segment that arrives at it: an approach
  // may go by a raised via point first) and when it sets off for it.
  const arriveAt = new Map(), leaveAt = new Map(), blendAt = new Map();
  for (const x of segs) {
    if (x.motion < 0) continue;
    if (x.arrives !== false) {
      arriveAt.set(x.motion, x.start + x.duration);
      blendAt.set(x.motion, x.blend || 0);
    }
    if (!leaveAt.has(x.motion)) leaveAt.set(x.motion, x.start);
  }

  function segmentAt(t) {
    let lo = 0, hi = segs.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (segs[mid].start <= t) lo = mid; else hi = mid - 1;
    }
    return segs[lo];
  }

  return {
    duration,
    segments: segs,
    attach,
    detach,
    fromTrajectory,
    // Joints [deg] at time t.
    jointsAt(t) {
      if (!segs.length) return robot.home_deg.slice();
      t = Math.min(Math.max(t, 0), duration);
      const seg = segmentAt(t);
      if (fromTrajectory) return alongPath(seg, t);
      const s = seg.duration > 0 ? Math.min(1, (t - seg.start) / seg.duration) : 1;
      return lerpJoints(seg.from, seg.to, smooth(s));
    },
    // The motion (index into plan.motions) the arm is heading for at time t, or -1.
    motionAt(t) {
      if (!segs.length) return -1;
      if (t >= duration) return -1;
      return segmentAt(Math.max(t, 0)).motion;
    },
    // [m] the jaws' opening at time t as the trajectory gives it (0: not given).
    jawOpeningAt(t) {
      if (!fromTrajectory || !segs.length) return 0;
      return segmentAt(Math.min(Math.max(t, 0), duration)).jaw || 0;
    },
    // When the arm reaches motion k (the end of its segment).
    timeOfMotion(k) { return arriveAt.get(k) || 0; },
    startOfMotion(k) { return leaveAt.get(k) || 0; },
    // [m] the blend radius the arm passes motion k with (0: it stops there).
    blendOfMotion(k) { return blendAt.get(k) || 0; },
  };
}
