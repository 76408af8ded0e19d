// calibration.js under node: the page's rigid fit recovers known transforms and refuses what
// labkit refuses (labkit's own fit is compared with this one in tests/live/test_live_browser.py).
import assert from "node:assert/strict";
import { test } from "node:test";
import {
  CalibrationError,
  MAX_RMS_RESIDUAL_M,
  checkFit,
  fitRigid,
  rotationFromQuaternion,
  symmetricEigen,
} from "../../src/calibration.js";

const apply = (r, t, p) => [0, 1, 2].map((i) => r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2] + t[i]);
const close = (actual, expected, tol, what) => {
  const flat = (v) => (Array.isArray(v) ? v.flat(2) : [v]);
  const [a, e] = [flat(actual), flat(expected)];
  assert.equal(a.length, e.length, what);
  a.forEach((v, i) => assert.ok(Math.abs(v - e[i]) <= tol, `${what}[${i}]: ${v} vs ${e[i]}`));
};
// A seeded generator (mulberry32): the same points on every run.
function random(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const unitQuaternion = (rand) => {
  const q = [rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5];
  const n = Math.hypot(...q);
  const sign = q[3] < 0 ? -1 : 1;
  return q.map((v) => (sign * v) / n);
};

test("a rotation from a quaternion is orthonormal with determinant +1", () => {
  const r = rotationFromQuaternion(unitQuaternion(random(1)));
  const rrt = [0, 1, 2].map((i) => [0, 1, 2].map((j) => r[i].reduce((s, v, k) => s + v * r[j][k], 0)));
  close(rrt, [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 1e-12, "R Rᵀ");
  const det =
    r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
    r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
    r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  assert.ok(Math.abs(det - 1) < 1e-12, `det ${det}`);
});

test("symmetricEigen diagonalises a symmetric matrix: A v = λ v", () => {
  const a = [[4, 1, 2, 0.5], [1, 3, 0, 1], [2, 0, 5, 2], [0.5, 1, 2, 1]];
  const { values, vectors } = symmetricEigen(a);
  values.forEach((lambda, k) => {
    const v = vectors[k];
    const av = a.map((row) => row.reduce((s, x, j) => s + x * v[j], 0));
    close(av, v.map((x) => lambda * x), 1e-9, `A v${k}`);
  });
  close(values.reduce((s, v) => s + v, 0), 13, 1e-9, "trace");
});

test("fitRigid recovers a known rotation and translation exactly", () => {
  const rand = random(7);
  for (let trial = 0; trial < 20; trial++) {
    const quaternion = unitQuaternion(rand);
    const rotation = rotationFromQuaternion(quaternion);
    const translation = [rand() * 2 - 1, rand() * 2, rand() * 2 - 1];
    const robot = Array.from({ length: 3 + (trial % 4) }, () => [rand() - 0.5, rand() - 0.5, rand()]);
    const headset = robot.map((p) => apply(rotation, translation, p));
    const fit = fitRigid(robot, headset);
    close(fit.rotation, rotation, 1e-9, "rotation");
    close(fit.translation, translation, 1e-9, "translation");
    close(fit.quaternion, quaternion, 1e-9, "quaternion (w ≥ 0)");
    assert.ok(fit.rmsResidual < 1e-9 && fit.maxResidual < 1e-9, `residual ${fit.rmsResidual}`);
    assert.equal(checkFit(fit), fit);
  }
});

test("noisy points give the residual of the noise, accepted under the limit", () => {
  const rand = random(3);
  const robot = [[0, 0, 0], [0.5, 0, 0], [0, 0.4, 0], [0, 0, 0.3], [0.3, 0.3, 0.3]];
  const headset = robot.map((p) => p.map((v) => v + (rand() - 0.5) * 0.004));
  const fit = checkFit(fitRigid(robot, headset));
  assert.ok(fit.rmsResidual > 0 && fit.rmsResidual < 0.004, `rms ${fit.rmsResidual}`);
  const rms = Math.sqrt(fit.residuals.reduce((s, r) => s + r * r, 0) / fit.residuals.length);
  close(fit.rmsResidual, rms, 1e-15, "rms of the residuals");
});

test("too few, mismatched, collinear or malformed points are refused with a CalibrationError", () => {
  const tri = [[0, 0, 0], [0.5, 0, 0], [0, 0.5, 0]];
  const cases = [
    [tri.slice(0, 2), tri.slice(0, 2), /at least 3 points; got 2/],
    [tri, tri.slice(1), /3 robot points but 2 headset points/],
    [[[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]], [[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]], /one line/],
    [[[0, 0, 0], [0.1, 0], [0, 0.1, 0]], tri, /robot_points\[1\] must be \[x, y, z\]/],
    [tri, [[0, 0, 0], [0.5, 0, NaN], [0, 0.5, 0]], /headset_points\[1\]/],
    ["points", tri, /robot_points must be a list/],
  ];
  for (const [robot, headset, message] of cases) {
    assert.throws(() => fitRigid(robot, headset), (error) => error instanceof CalibrationError && message.test(error.message));
  }
});

test("checkFit refuses an RMS residual above the limit and names the worst point", () => {
  assert.equal(MAX_RMS_RESIDUAL_M, 0.02); // labkit.live.calibration.MAX_RMS_RESIDUAL_M
  const robot = [[0, 0, 0], [0.5, 0, 0], [0, 0.5, 0], [0, 0, 0.5]];
  const headset = [[0, 0, 0], [0.5, 0, 0], [0, 0.5, 0], [0, 0, 0.62]];
  const fit = fitRigid(robot, headset);
  assert.throws(() => checkFit(fit), (error) => error instanceof CalibrationError &&
    /calibration refused: RMS residual 0\.\d+ m exceeds 0\.020 m \(point 4 is off/.test(error.message));
  assert.equal(checkFit(fit, 1), fit); // a looser limit accepts it
});
