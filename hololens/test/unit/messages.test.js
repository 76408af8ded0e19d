// messages.js: what the page makes of labkit's messages and what it sends back.
import assert from "node:assert/strict";
import { test } from "node:test";
import {
  calibrationVerdict,
  placementOfFit,
  placingMessage,
  renderEcho,
  sessionChange,
  transformUpdate,
  trialOverNote,
  wsUrlFor,
} from "../../src/messages.js";

test("the WebSocket URL follows the page's scheme and carries the token, escaped", () => {
  assert.equal(wsUrlFor({ protocol: "http:", host: "127.0.0.1:8765" }, "a b"), "ws://127.0.0.1:8765/ws?token=a%20b");
  assert.equal(wsUrlFor({ protocol: "https:", host: "lab:9" }, "t"), "wss://lab:9/ws?token=t");
});

test("a trial ends on the events labkit writes, with its end reason", () => {
  const over = ["end", "abort"];
  // As labkit.study.trial_messages writes them: event end/abort, data.end_reason.
  const end = { event: "end", tick: 3000, detail: "goal_reached", data: { end_reason: "goal_reached", ticks: 3000 } };
  assert.equal(trialOverNote(end, over), "trial end: goal_reached");
  assert.equal(trialOverNote({ event: "abort", data: { end_reason: "operator" } }, over), "trial abort: operator");
  assert.equal(trialOverNote({ event: "end" }, over), "trial end");
  for (const other of [{ event: "start" }, { event: "forgetting" }, { event: "pause" }, null, "end"]) {
    assert.equal(trialOverNote(other, over), null, JSON.stringify(other));
  }
  // Only the server's list counts: an event it does not name ends nothing.
  assert.equal(trialOverNote({ event: "goal_reached" }, over), null);
});

test("/tf gives the end effector (robot frame) or the calibration, nothing else", () => {
  const rotation = { x: 0, y: 0, z: 0, w: 1 };
  const ee = { parent_frame_id: "robot_base", child_frame_id: "end_effector", translation: { x: 0.3, y: 0, z: 0.45 }, rotation };
  assert.deepEqual(transformUpdate(ee), { effector: [0.3, 0, 0.45] });
  const cal = { parent_frame_id: "headset", child_frame_id: "robot_base", translation: { x: 1, y: 2, z: 3 }, rotation };
  assert.deepEqual(transformUpdate(cal), { calibration: { rotation, translation: { x: 1, y: 2, z: 3 } } });
  assert.equal(transformUpdate({ parent_frame_id: "world", child_frame_id: "robot_base" }), null);
  assert.equal(transformUpdate(null), null);
});

test("labkit's calibration verdict: accepted with its RMS in mm, or refused with its reason", () => {
  const rotation = { x: 0, y: 0, z: 0, w: 1 };
  const translation = { x: 0.1, y: 0.2, z: 0.3 };
  assert.deepEqual(calibrationVerdict({ accepted: true, rotation, translation, rms_residual_m: 0.00346 }), {
    accepted: true, calibration: { rotation, translation }, rmsM: 0.00346, message: "calibrated (RMS 3.5 mm)",
  });
  assert.deepEqual(calibrationVerdict({ accepted: false, reason: "calibration refused: RMS residual 0.081 m" }), {
    accepted: false, message: "calibration refused: RMS residual 0.081 m",
  });
  assert.deepEqual(calibrationVerdict({ accepted: false, reason: null }), { accepted: false, message: "calibration refused" });
});

test("the page's own fit places the scene; the prompt counts the points", () => {
  const fit = { quaternion: [0, 0, 0.6, 0.8], translation: [1, 2, 3], rmsResidual: 0.0042 };
  assert.deepEqual(placementOfFit(fit), { rotation: { x: 0, y: 0, z: 0.6, w: 0.8 }, translation: { x: 1, y: 2, z: 3 } });
  assert.equal(placingMessage(2), "2 of at least 3 points placed");
  assert.equal(placingMessage(4, fit), "4 points, RMS 4.2 mm: squeeze to confirm");
});

test("the render echo carries the frame's own log time as a decimal string", () => {
  const logTimeNs = 1_800_000_000_123_456_789n; // beyond a JS number's 2^53
  assert.deepEqual(renderEcho(logTimeNs, 3, 1234.5), { log_time_ns: "1800000000123456789", entities: 3, client_time_ms: 1234.5 });
  assert.deepEqual(Object.keys(renderEcho(1n, 0, 0)), ["log_time_ns", "entities", "client_time_ms"]);
});

test("the first connection is no restart; only a new instance after a drop is", () => {
  // First serverInfo of the page: nothing to compare with.
  assert.equal(sessionChange(null, "1798082308145", false), null);
  // A reconnect to the same instance (the network dropped, the server did not).
  assert.equal(sessionChange("1798082308145", "1798082308145", false), null);
  // A reconnect to another instance: the server restarted.
  assert.equal(sessionChange("1798082308145", "1798082399999", false), "restarted");
  // A new session on the same socket: the server reset it (a replay starting over).
  assert.equal(sessionChange("1798082308145", "1798082310359", true), "reset");
});
