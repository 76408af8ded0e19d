// The desktop preview's aids: the robot base frame (axes), a grid on its floor (the z = 0 plane)
// and each goal's label. Only in the preview: in immersive-ar the participant sees labkit's
// overlay and nothing else, as the protocol's AR condition defines it.
import * as THREE from "three";

export const AXES_M = 0.2; // x red, y green, z blue, as three.js draws them
export const GRID_M = 2;
export const GRID_DIVISIONS = 20; // 10 cm squares
const LABEL_LIFT_M = 0.05; // above the goal marker, clear of it
// Labels keep one size on the screen (no perspective): about 18 px on a 600 px high view.
const LABEL_HEIGHT = 0.028;

/** A goal entity's label text (its goal id, from the entity's metadata), or null for others. */
export function goalLabel(entity) {
  const meta = entity?.metadata ?? [];
  const value = (key) => {
    const found = meta.find((m) => m?.key === key)?.value;
    return typeof found === "string" && found ? found : null;
  };
  // The goal's name where the scene carries it (labkit's AR channel does), else its id.
  return value("goal_name") ?? value("goal_id");
}

function labelSprite(text) {
  const canvas = document.createElement("canvas");
  const ctx = canvas.getContext("2d");
  const font = "40px sans-serif";
  ctx.font = font;
  canvas.width = Math.ceil(ctx.measureText(text).width) + 16;
  canvas.height = 56;
  ctx.font = font;
  ctx.fillStyle = "rgba(255, 255, 255, 0.85)";
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.fillStyle = "#222";
  ctx.textBaseline = "middle";
  ctx.fillText(text, 8, canvas.height / 2);
  const texture = new THREE.CanvasTexture(canvas);
  // Drawn over the scene without hiding what is behind it from the depth test.
  const material = new THREE.SpriteMaterial({
    map: texture,
    transparent: true,
    depthWrite: false,
    sizeAttenuation: false,
  });
  const sprite = new THREE.Sprite(material);
  sprite.scale.set((LABEL_HEIGHT * canvas.width) / canvas.height, LABEL_HEIGHT, 1);
  sprite.center.set(0.5, 0);
  sprite.name = `label:${text}`;
  sprite.userData.text = text;
  return sprite;
}

export class PreviewAids {
  /** Adds the aids under `robotBase` (the robot base frame, z up). */
  constructor(robotBase) {
    this.group = new THREE.Group();
    this.group.name = "preview-aids";
    this.axes = new THREE.AxesHelper(AXES_M);
    this.axes.name = "robot_base-axes";
    // Over the grid's centre lines, which run along the same x and y axes.
    this.axes.material.depthTest = false;
    this.axes.renderOrder = 1;
    this.grid = new THREE.GridHelper(GRID_M, GRID_DIVISIONS, 0x9a9a9a, 0xdedede);
    this.grid.name = "floor-grid";
    this.grid.rotation.x = Math.PI / 2; // three's grid lies in x-z; the robot's floor is x-y
    this.labels = new THREE.Group();
    this.labels.name = "goal-labels";
    this.byEntity = new Map(); // entity id -> sprite
    this.group.add(this.grid, this.axes, this.labels);
    robotBase.add(this.group);
  }

  set visible(on) {
    this.group.visible = on;
  }

  get visible() {
    return this.group.visible;
  }

  /** One label per goal entity of `model`, above its goal marker (its last sphere). */
  update(model) {
    for (const [id, entry] of model.entities) {
      const text = goalLabel(entry.source);
      const marker = entry.parts.spheres.at(-1);
      let sprite = this.byEntity.get(id);
      if (text === null || !marker) {
        if (sprite) this.drop(id);
        continue;
      }
      if (!sprite || sprite.userData.text !== text) {
        if (sprite) this.drop(id);
        sprite = labelSprite(text);
        this.byEntity.set(id, sprite);
        this.labels.add(sprite);
      }
      // Entity groups sit at the robot base's origin; a marker's position is in that frame.
      sprite.position.copy(marker.position);
      sprite.position.z += marker.scale.z / 2 + LABEL_LIFT_M;
    }
    for (const id of [...this.byEntity.keys()]) if (!model.entities.has(id)) this.drop(id);
  }

  drop(id) {
    const sprite = this.byEntity.get(id);
    if (!sprite) return;
    this.labels.remove(sprite);
    sprite.material.map.dispose();
    sprite.material.dispose();
    this.byEntity.delete(id);
  }

  /** What scripts (tests) read: the aids as drawn. */
  describe() {
    const frameOf = (object) => object.parent?.parent?.name ?? null;
    return {
      visible: this.group.visible,
      axes: { frame: frameOf(this.axes), sizeM: AXES_M, visible: this.axes.visible },
      grid: {
        frame: frameOf(this.grid),
        sizeM: GRID_M,
        divisions: GRID_DIVISIONS,
        // The grid's normal in the robot base frame: its floor is the z = 0 plane.
        normal: new THREE.Vector3(0, 1, 0).applyEuler(this.grid.rotation).toArray().map((v) => Math.round(v * 1e6) / 1e6),
      },
      labels: [...this.byEntity].map(([entity, sprite]) => ({
        entity,
        text: sprite.userData.text,
        position: sprite.position.toArray(),
      })),
    };
  }
}
