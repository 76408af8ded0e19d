// The robot base frame in the headset's space: least-squares rigid fit of placed points.
//
// The same fit as labkit/live/calibration.py (which has the final word: the page shows this
// one for confirmation, labkit recomputes and records its own). Horn's closed form with unit
// quaternions gives the rotation R minimising sum_i |R x_i + t - y_i|^2 over proper rotations,
// the same optimum as Kabsch's SVD method:
//   S = sum_i (x_i - xbar)(y_i - ybar)^T, N(S) the symmetric 4x4 matrix of Horn (1987),
//   q = the eigenvector of N's largest eigenvalue, R = R(q), t = ybar - R xbar.
// B. K. P. Horn, "Closed-form solution of absolute orientation using unit quaternions",
// J. Opt. Soc. Am. A 4 (1987) 629-642.

/** Largest RMS residual accepted, metres (labkit.live.calibration.MAX_RMS_RESIDUAL_M). */
export const MAX_RMS_RESIDUAL_M = 0.02;

export class CalibrationError extends Error {}

// Eigen-decomposition of a symmetric matrix (array of rows) by cyclic Jacobi rotations.
export function symmetricEigen(matrix) {
  const n = matrix.length;
  const a = matrix.map((row) => row.slice());
  const v = a.map((_, i) => a.map((__, j) => (i === j ? 1 : 0)));
  for (let sweep = 0; sweep < 64; sweep++) {
    let off = 0;
    for (let p = 0; p < n; p++) for (let q = p + 1; q < n; q++) off += a[p][q] * a[p][q];
    if (off < 1e-30) break;
    for (let p = 0; p < n; p++) {
      for (let q = p + 1; q < n; q++) {
        if (Math.abs(a[p][q]) < 1e-300) continue;
        const theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
        const c = 1 / Math.sqrt(t * t + 1);
        const s = t * c;
        for (let k = 0; k < n; k++) {
          const akp = a[k][p];
          const akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (let k = 0; k < n; k++) {
          const apk = a[p][k];
          const aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (let k = 0; k < n; k++) {
          const vkp = v[k][p];
          const vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  const values = a.map((row, i) => row[i]);
  const vectors = values.map((_, j) => v.map((row) => row[j]));
  return { values, vectors };
}

function points(name, value) {
  if (!Array.isArray(value)) throw new CalibrationError(`calibration: ${name} must be a list of [x, y, z] points`);
  return value.map((p, i) => {
    if (!Array.isArray(p) || p.length !== 3 || !p.every(Number.isFinite)) {
      throw new CalibrationError(`calibration: ${name}[${i}] must be [x, y, z] in metres`);
    }
    return p.map(Number);
  });
}

const mean = (pts) => [0, 1, 2].map((k) => pts.reduce((s, p) => s + p[k], 0) / pts.length);

export function rotationFromQuaternion([x, y, z, w]) {
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
  ];
}

const apply = (r, t, p) => [0, 1, 2].map((i) => r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2] + t[i]);

/**
 * Fit headsetPoints ~ R robotPoints + t. Returns {rotation (3x3 rows), quaternion [x, y, z, w],
 * translation, residuals, rmsResidual, maxResidual}; throws CalibrationError for fewer than 3
 * points, mismatched counts or points on one line.
 */
export function fitRigid(robotPoints, headsetPoints) {
  const x = points("robot_points", robotPoints);
  const y = points("headset_points", headsetPoints);
  if (x.length !== y.length) {
    throw new CalibrationError(`calibration: ${x.length} robot points but ${y.length} headset points`);
  }
  if (x.length < 3) throw new CalibrationError(`calibration needs at least 3 points; got ${x.length}`);
  const xc = mean(x);
  const yc = mean(y);
  const dx = x.map((p) => p.map((v, k) => v - xc[k]));
  const dy = y.map((p) => p.map((v, k) => v - yc[k]));
  const cov = [0, 1, 2].map((a) => [0, 1, 2].map((b) => dx.reduce((s, p) => s + p[a] * p[b], 0)));
  const spread = symmetricEigen(cov).values.map((v) => Math.sqrt(Math.max(v, 0))).sort((a, b) => b - a);
  if (spread[1] < 0.01) {
    throw new CalibrationError("calibration: the robot points lie on one line; place points spanning a triangle");
  }
  const S = [0, 1, 2].map((a) => [0, 1, 2].map((b) => dx.reduce((s, p, i) => s + p[a] * dy[i][b], 0)));
  const [[sxx, sxy, sxz], [syx, syy, syz], [szx, szy, szz]] = S;
  const N = [
    [sxx + syy + szz, syz - szy, szx - sxz, sxy - syx],
    [syz - szy, sxx - syy - szz, sxy + syx, szx + sxz],
    [szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy],
    [sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz],
  ];
  const { values, vectors } = symmetricEigen(N);
  const best = values.indexOf(Math.max(...values));
  let [w, qx, qy, qz] = vectors[best];
  const norm = Math.hypot(w, qx, qy, qz);
  const sign = w < 0 ? -1 : 1;
  [w, qx, qy, qz] = [w, qx, qy, qz].map((v) => (sign * v) / norm);
  const quaternion = [qx, qy, qz, w];
  const rotation = rotationFromQuaternion(quaternion);
  const rc = apply(rotation, [0, 0, 0], xc);
  const translation = yc.map((v, k) => v - rc[k]);
  const residuals = x.map((p, i) => {
    const q = apply(rotation, translation, p);
    return Math.hypot(q[0] - y[i][0], q[1] - y[i][1], q[2] - y[i][2]);
  });
  const rmsResidual = Math.sqrt(residuals.reduce((s, r) => s + r * r, 0) / residuals.length);
  return { rotation, quaternion, translation, residuals, rmsResidual, maxResidual: Math.max(...residuals) };
}

/** The fit, or a CalibrationError when its RMS residual exceeds maxRms (metres). */
export function checkFit(fit, maxRms = MAX_RMS_RESIDUAL_M) {
  if (fit.rmsResidual > maxRms) {
    const worst = fit.residuals.indexOf(fit.maxResidual);
    throw new CalibrationError(
      `calibration refused: RMS residual ${fit.rmsResidual.toFixed(3)} m exceeds ${maxRms.toFixed(3)} m ` +
        `(point ${worst + 1} is off by ${fit.maxResidual.toFixed(3)} m); place the points again`,
    );
  }
  return fit;
}
