// channels.js: the names come from the server, checked before the page uses them.
import assert from "node:assert/strict";
import { test } from "node:test";
import { CHANNELS_URL, loadChannels, parseChannels, publishedTopics, subscribedTopics } from "../../src/channels.js";

// What labkit.live.transport.page_channels() serves (tests/live/test_live_bundle.py checks the
// server's side of the same shape).
const SERVED = {
  scene: "/ar/scene", tf: "/tf", events: "/trial/events", calibration: "/ar/calibration",
  rendered: "/ar/rendered", trial_over: ["end", "abort"],
};

test("the served names give the subscriptions and the client channels", () => {
  const names = parseChannels(SERVED);
  assert.deepEqual(subscribedTopics(names), ["/ar/scene", "/tf", "/trial/events", "/ar/calibration"]);
  assert.deepEqual(publishedTopics(names), ["/ar/rendered", "/ar/calibration"]);
  assert.deepEqual(names.trialOver, ["end", "abort"]);
  assert.ok(Object.isFrozen(names) && Object.isFrozen(names.trialOver));
});

test("a topic missing or not a topic, or no trial-over events, is refused with the reason", () => {
  assert.throws(() => parseChannels(null), /expected a JSON object/);
  assert.throws(() => parseChannels({ ...SERVED, scene: undefined }), /scene must be a topic/);
  assert.throws(() => parseChannels({ ...SERVED, tf: "tf" }), /tf must be a topic.*"tf"/);
  assert.throws(() => parseChannels({ ...SERVED, trial_over: [] }), /trial_over must be a non-empty list/);
  assert.throws(() => parseChannels({ ...SERVED, trial_over: ["end", 3] }), /trial_over/);
});

test("loadChannels fetches the served names and reports a failed answer", async () => {
  const asked = [];
  const answer = (ok, status, body) => async (url, options) => {
    asked.push([url, options]);
    return { ok, status, json: async () => body };
  };
  const names = await loadChannels(answer(true, 200, SERVED));
  assert.equal(names.rendered, "/ar/rendered");
  assert.deepEqual(asked[0], [CHANNELS_URL, { cache: "no-store" }]);
  await assert.rejects(loadChannels(answer(false, 404, null)), /answered 404/);
  await assert.rejects(loadChannels(answer(true, 200, { scene: "/ar/scene" })), /tf must be a topic/);
});
