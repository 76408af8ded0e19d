// What the page makes of labkit's messages, and what it sends back: pure functions (no DOM, no
// three.js, no socket), so node's test runner checks them without a browser.

/** The live server's WebSocket URL for the page served from `location`, with the token. */
export function wsUrlFor(location, token) {
  const scheme = location.protocol === "https:" ? "wss" : "ws";
  return `${scheme}://${location.host}/ws?token=${encodeURIComponent(token)}`;
}

/**
 * A /trial/events message that ends the trial: the note to show ("trial end: goal_reached"),
 * or null for any other event. labkit writes an `end` (or `abort`) event and says how the
 * trial ended in data.end_reason; `trialOver` lists those events (from the server).
 */
export function trialOverNote(value, trialOver) {
  if (value === null || typeof value !== "object" || !trialOver.includes(value.event)) return null;
  const reason = value.data?.end_reason;
  return typeof reason === "string" && reason ? `trial ${value.event}: ${reason}` : `trial ${value.event}`;
}

/**
 * A /tf message: {effector: [x, y, z]} for robot_base -> end_effector (the robot frame),
 * {calibration: {rotation, translation}} for headset -> robot_base, null for any other.
 */
export function transformUpdate(value) {
  const parent = value?.parent_frame_id;
  const child = value?.child_frame_id;
  if (parent === "robot_base" && child === "end_effector") {
    const t = value.translation;
    return { effector: [t.x, t.y, t.z] };
  }
  if (parent === "headset" && child === "robot_base") {
    return { calibration: { rotation: value.rotation, translation: value.translation } };
  }
  return null;
}

const millimetres = (metres) => (metres * 1000).toFixed(1);

/**
 * labkit's /ar/calibration verdict: {accepted: true, calibration, rmsM, message} or
 * {accepted: false, message} (labkit's reason for the refusal).
 */
export function calibrationVerdict(value) {
  if (value?.accepted) {
    return {
      accepted: true,
      calibration: { rotation: value.rotation, translation: value.translation },
      rmsM: value.rms_residual_m,
      message: `calibrated (RMS ${millimetres(value.rms_residual_m)} mm)`,
    };
  }
  return { accepted: false, message: value?.reason ?? "calibration refused" };
}

/** The page's own fit (calibration.js) as the {rotation, translation} the scene is placed by. */
export function placementOfFit(fit) {
  const [x, y, z, w] = fit.quaternion;
  const [tx, ty, tz] = fit.translation;
  return { rotation: { x, y, z, w }, translation: { x: tx, y: ty, z: tz } };
}

/** The experimenter's prompt while placing points (count placed, and the fit once there are 3). */
export function placingMessage(count, fit = null) {
  if (fit) return `${count} points, RMS ${millimetres(fit.rmsResidual)} mm: squeeze to confirm`;
  return `${count} of at least 3 points placed`;
}

/**
 * The /ar/rendered echo of the frame just drawn: its own log time (a decimal string: ns do
 * not fit a JS number), the entities shown and the page's clock (the headset's clock is not
 * labkit's, so labkit measures the round trip on its own).
 */
export function renderEcho(logTimeNs, entities, clientTimeMs) {
  return { log_time_ns: logTimeNs.toString(), entities, client_time_ms: clientTimeMs };
}

/**
 * What a serverInfo's sessionId means for the page: null on the first connection and for the
 * same server instance; "restarted" when a reconnect reaches another instance (the sessionId
 * changed across the drop); "reset" when the server starts a new session while the page stays
 * connected (a replay starting over). `known` is the last sessionId seen (null before any);
 * `sameSocket` says whether this socket already brought one.
 */
export function sessionChange(known, received, sameSocket) {
  if (known === null || received === known) return null;
  return sameSocket ? "reset" : "restarted";
}
