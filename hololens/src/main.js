// labkit's headset page: the live AR scene in WebXR immersive-ar (HoloLens 2) or as a desktop
// 3-D preview. See hololens/README.md.
import * as THREE from "three";
import { CalibrationError, MAX_RMS_RESIDUAL_M, checkFit, fitRigid } from "./calibration.js";
import { loadChannels, publishedTopics, subscribedTopics } from "./channels.js";
import { LiveConnection } from "./connection.js";
import {
  calibrationVerdict,
  placementOfFit,
  placingMessage,
  renderEcho,
  transformUpdate,
  trialOverNote,
  wsUrlFor,
} from "./messages.js";
import { PreviewAids } from "./preview.js";
import { SceneModel } from "./scene.js";
import { StatusPanel } from "./status.js";
// Preview background: a known, opaque colour (tests predict pixels over it).
const PREVIEW_BACKGROUND = [1, 1, 1];
const BAR_PX = 28; // the status bar above the canvas (index.html)

// Colours exactly as labkit sends them: no sRGB conversion anywhere.
THREE.ColorManagement.enabled = false;

const params = new URLSearchParams(location.search);
const token = params.get("token") ?? "";
const wsUrl = wsUrlFor(location, token);
const CHANNELS_RETRY_MS = 1000;

const renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: true });
renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
renderer.setPixelRatio(1);
renderer.setSize(innerWidth, innerHeight - BAR_PX);
renderer.setClearColor(new THREE.Color(...PREVIEW_BACKGROUND), 1);
renderer.xr.enabled = true;
renderer.xr.setReferenceSpaceType("local-floor");
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(50, innerWidth / (innerHeight - BAR_PX), 0.01, 50);
scene.add(camera);
// The robot base frame (z up, as labkit's poses) placed in the page's space (y up).
const robotBase = new THREE.Group();
robotBase.name = "robot_base";
scene.add(robotBase);
const model = new SceneModel(robotBase);
const aids = new PreviewAids(robotBase); // axes, grid, goal labels: the preview only
const placed = new THREE.Group(); // calibration points as placed, in headset space
scene.add(placed);

const status = new StatusPanel(document.getElementById("status"), camera);
const state = {
  connected: false,
  framesReceived: 0,
  framesRendered: 0,
  entities: 0,
  lastLogTimeNs: null,
  frameAgeMs: null,
  calibrated: false,
  calibrationRmsM: null,
  calibrationMessage: "not calibrated",
  xr: false,
  blendMode: null,
  reconnects: 0,
  why: "connecting",
};
let lastFrameAt = null;
let pendingEcho = null;
let effector = null; // robot_base -> end_effector translation (robot frame), from /tf
let calibration = null; // {quaternion, translation} robot_base in headset space
let framed = false;
const points = { robot: [], headset: [] };
let channels = null; // the topic names, from the server (channels.js)
let connection = null;

function placeUncalibrated() {
  // z-up robot frame -> y-up page: -90 degrees about x; a metre in front, at table height.
  robotBase.quaternion.setFromAxisAngle(new THREE.Vector3(1, 0, 0), -Math.PI / 2);
  robotBase.position.set(0, state.xr ? 0.8 : 0, state.xr ? -1.0 : 0);
}

function placeCalibrated() {
  const { rotation: q, translation: t } = calibration;
  robotBase.quaternion.set(q.x, q.y, q.z, q.w);
  robotBase.position.set(t.x, t.y, t.z);
}

function placeRobot() {
  if (calibration) placeCalibrated();
  else placeUncalibrated();
  aids.visible = !state.xr;
  robotBase.updateMatrixWorld(true);
}
placeRobot();

function frameCamera() {
  // Desktop preview: look at the overlay's bounding box (not the grid's) from the front,
  // slightly above.
  const box = new THREE.Box3();
  for (const { group } of model.entities.values()) box.expandByObject(group);
  if (box.isEmpty()) return;
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.1);
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2)) * 1.15;
  camera.position.copy(centre).add(new THREE.Vector3(0, 0.35, 1).normalize().multiplyScalar(distance));
  camera.lookAt(centre);
  camera.updateMatrixWorld(true);
  framed = true;
}

function clearScene(why) {
  model.clear();
  state.entities = 0;
  pendingEcho = null;
  framed = false;
  status.note(why);
}

function onMessage(topic, logTimeNs, value) {
  if (topic === channels.scene) {
    state.framesReceived += 1;
    model.apply(value, performance.now());
    state.entities = model.size;
    state.lastLogTimeNs = logTimeNs.toString();
    lastFrameAt = performance.now();
    pendingEcho = { logTimeNs, entities: model.size };
    if (!framed && !state.xr) frameCamera();
  } else if (topic === channels.tf) {
    const update = transformUpdate(value);
    if (update?.effector) effector = update.effector;
    if (update?.calibration) {
      calibration = update.calibration;
      placeRobot();
    }
  } else if (topic === channels.calibration) {
    const verdict = calibrationVerdict(value);
    state.calibrationMessage = verdict.message;
    if (verdict.accepted) {
      calibration = verdict.calibration;
      state.calibrated = true;
      state.calibrationRmsM = verdict.rmsM;
      placeRobot();
    }
  } else if (topic === channels.events) {
    const note = trialOverNote(value, channels.trialOver);
    if (note !== null) clearScene(note);
  }
}

function connect(names) {
  channels = names;
  connection = new LiveConnection(wsUrl, subscribedTopics(names), publishedTopics(names), {
    onStatus(connected, why) {
      state.connected = connected;
      state.why = why;
      state.reconnects = connection?.reconnects ?? 0;
      // A stale overlay misleads the participant: nothing is shown while offline.
      if (!connected) clearScene(why);
    },
    onSession(change) {
      // A first connection says nothing; a new instance after a drop, or a new session on the
      // same one (a replay starting over), clears what the old one drew.
      clearScene(change === "restarted" ? "server restarted" : "server started a new session");
    },
    onMessage,
  });
}

async function start() {
  // The channel names come first: without them there is nothing to subscribe to.
  for (;;) {
    try {
      connect(await loadChannels(fetch));
      return;
    } catch (error) {
      state.why = error.message;
      await new Promise((resolve) => setTimeout(resolve, CHANNELS_RETRY_MS));
    }
  }
}
start();

function sendCalibration(robotPoints, headsetPoints) {
  // The page's own fit, for the experimenter to confirm; labkit recomputes and decides.
  const fit = checkFit(fitRigid(robotPoints, headsetPoints));
  connection?.publish(channels.calibration, { robot_points: robotPoints, headset_points: headsetPoints });
  return fit;
}

function locate(id, kind = "spheres", index = -1) {
  const world = model.worldPosition(id, kind, index);
  if (!world) return null;
  const ndc = world.clone().project(camera);
  const rect = renderer.domElement.getBoundingClientRect();
  return { x: rect.left + ((ndc.x + 1) / 2) * rect.width, y: rect.top + ((1 - ndc.y) / 2) * rect.height };
}

// What scripts (tests, monitoring) read; see hololens/README.md.
window.labkitAR = Object.assign(state, {
  locate,
  fitRigid,
  checkFit,
  CalibrationError,
  maxRmsResidualM: MAX_RMS_RESIDUAL_M,
  calibrate: sendCalibration,
  background: PREVIEW_BACKGROUND,
  preview: () => aids.describe(),
});

// -- WebXR -------------------------------------------------------------------------------------
const button = document.getElementById("enter-ar");
async function setUpXR() {
  if (!navigator.xr || !(await navigator.xr.isSessionSupported("immersive-ar").catch(() => false))) {
    button.textContent = "AR not available (3-D preview)";
    button.disabled = true;
    return;
  }
  button.disabled = false;
  button.textContent = "Enter AR";
  button.onclick = async () => {
    const session = await navigator.xr.requestSession("immersive-ar", {
      requiredFeatures: ["local-floor"],
    });
    session.addEventListener("end", () => {
      state.xr = false;
      renderer.setClearColor(new THREE.Color(...PREVIEW_BACKGROUND), 1);
      placeRobot();
      framed = false;
    });
    session.addEventListener("select", (event) => addPoint(event));
    session.addEventListener("squeeze", () => confirmPoints());
    renderer.setClearColor(0x000000, 0); // alpha-blend: the room shows through
    await renderer.xr.setSession(session);
    state.xr = true;
    state.blendMode = session.environmentBlendMode ?? null;
    placeRobot();
  };
}
setUpXR();

function addPoint(event) {
  // The experimenter moved the end effector to a spot and pinches there: one point pair.
  if (!effector) {
    status.note("no robot position yet (/tf): cannot place a point");
    return;
  }
  const space = event.inputSource.gripSpace ?? event.inputSource.targetRaySpace;
  const pose = event.frame.getPose(space, renderer.xr.getReferenceSpace());
  if (!pose) return;
  const p = pose.transform.position;
  points.robot.push([...effector]);
  points.headset.push([p.x, p.y, p.z]);
  const marker = new THREE.Mesh(new THREE.SphereGeometry(0.01), new THREE.MeshBasicMaterial({ color: 0x00ffff }));
  marker.position.set(p.x, p.y, p.z);
  placed.add(marker);
  if (points.robot.length >= 3) {
    try {
      const fit = checkFit(fitRigid(points.robot, points.headset));
      calibration = placementOfFit(fit);
      placeRobot(); // shown for confirmation: squeeze to send, pinch to add points
      state.calibrationMessage = placingMessage(points.robot.length, fit);
    } catch (error) {
      state.calibrationMessage = error.message;
    }
  } else {
    state.calibrationMessage = placingMessage(points.robot.length);
  }
}

function confirmPoints() {
  try {
    sendCalibration(points.robot, points.headset);
    state.calibrationMessage = "sent to labkit for checking";
  } catch (error) {
    state.calibrationMessage = error.message;
  }
  points.robot = [];
  points.headset = [];
  placed.clear();
}

// -- the frame loop ----------------------------------------------------------------------------
addEventListener("resize", () => {
  camera.aspect = innerWidth / (innerHeight - BAR_PX);
  camera.updateProjectionMatrix();
  renderer.setSize(innerWidth, innerHeight - BAR_PX);
});

renderer.setAnimationLoop(() => {
  const now = performance.now();
  model.expire(now);
  state.entities = model.size;
  state.frameAgeMs = lastFrameAt === null ? null : now - lastFrameAt;
  state.reconnects = connection?.reconnects ?? 0;
  status.update(state);
  if (aids.visible) aids.update(model);
  renderer.render(scene, camera);
  if (pendingEcho !== null) {
    // Rendered: echo the frame's own log_time (the headset's clock is not the PC's).
    const echo = renderEcho(pendingEcho.logTimeNs, pendingEcho.entities, now);
    pendingEcho = null;
    state.framesRendered += 1;
    connection?.publish(channels.rendered, echo);
  }
});
