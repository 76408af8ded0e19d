// The small status line: connection, frame age, calibration. A DOM line in the preview; in
// immersive-ar (no DOM there) the same text on a head-locked sprite below the line of sight.
import * as THREE from "three";

/** The status line's text for the page's state (and the latest note, if any). */
export function statusText(state, note = "") {
  const age = state.frameAgeMs === null ? "no frame yet" : `frame age ${Math.round(state.frameAgeMs)} ms`;
  const link = state.connected ? "connected" : `offline: ${state.why}, reconnecting`;
  return `${link} · ${age} · ${state.entities} entities · ${state.calibrationMessage}` + (note ? ` · ${note}` : "");
}

export class StatusPanel {
  constructor(element, camera) {
    this.element = element;
    this.message = "";
    this.text = "";
    const canvas = document.createElement("canvas");
    canvas.width = 1024;
    canvas.height = 64;
    this.canvas = canvas;
    this.texture = new THREE.CanvasTexture(canvas);
    this.sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: this.texture, transparent: true, depthTest: false }));
    this.sprite.position.set(0, -0.25, -1);
    this.sprite.scale.set(0.6, 0.0375, 1);
    this.sprite.visible = false;
    camera.add(this.sprite);
  }

  note(message) {
    this.message = message;
  }

  update(state) {
    const text = statusText(state, this.message);
    this.sprite.visible = state.xr;
    if (text === this.text) return;
    this.text = text;
    this.element.textContent = text;
    this.element.dataset.connected = String(state.connected);
    if (state.xr) {
      const ctx = this.canvas.getContext("2d");
      ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
      ctx.fillStyle = "rgba(0, 0, 0, 0.5)";
      ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
      ctx.font = "32px sans-serif";
      ctx.fillStyle = state.connected ? "#9f9" : "#f99";
      ctx.textBaseline = "middle";
      ctx.fillText(text, 12, this.canvas.height / 2);
      this.texture.needsUpdate = true;
    }
  }
}
