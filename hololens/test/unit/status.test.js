// status.js's text: what the experimenter reads in the preview's bar and on the AR sprite.
import assert from "node:assert/strict";
import { test } from "node:test";
import { statusText } from "../../src/status.js";

const base = { connected: true, why: "connected", frameAgeMs: null, entities: 0, calibrationMessage: "not calibrated" };

test("connected, no frame yet, not calibrated", () => {
  assert.equal(statusText(base), "connected · no frame yet · 0 entities · not calibrated");
});

test("offline says why and that it reconnects; the frame age is rounded; a note is appended", () => {
  const state = { ...base, connected: false, why: "closed (1006)", frameAgeMs: 33.6, entities: 3 };
  assert.equal(statusText(state, "trial end: goal_reached"),
    "offline: closed (1006), reconnecting · frame age 34 ms · 3 entities · not calibrated · trial end: goal_reached");
});
