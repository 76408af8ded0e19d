// preview.js: the preview's goal labels come from the goal entities' metadata.
import assert from "node:assert/strict";
import { test } from "node:test";
import { goalLabel } from "../../src/preview.js";

test("a goal entity is labelled with its name, else its goal id; other entities are not", () => {
  // As labkit.feedback.ar.build_scene_update writes a goal entity.
  const goal = { id: "goal/left", metadata: [{ key: "goal_id", value: "left" }, { key: "belief", value: "0.333333" }] };
  assert.equal(goalLabel(goal), "left");
  const named = { id: "goal/left", metadata: [{ key: "goal_id", value: "left" }, { key: "goal_name", value: "Left shelf" }] };
  assert.equal(goalLabel(named), "Left shelf");
  for (const other of [{ id: "x", metadata: [] }, { id: "y" }, { metadata: [{ key: "goal_id", value: "" }] }, null]) {
    assert.equal(goalLabel(other), null, JSON.stringify(other));
  }
});
