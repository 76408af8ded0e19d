// foxglove.SceneUpdate (JSON) -> three.js objects, generically.
//
// Every entity becomes a Group under the scene root, keyed by its id; a new message with the
// same id replaces its primitives (updated in place when the counts match, so a 60 Hz stream
// allocates nothing). Supported primitives: spheres, cubes, cylinders, arrows, lines (strip,
// loop, list; per-point colours), texts (sprites, billboard). Colours are used exactly as sent
// (r, g, b, a in [0, 1]; colour management off): the belief -> colour/alpha mapping is labkit's
// (labkit/feedback/ar.py), never the page's. Deletions: type 0 (matching id), 1 (all).
// Lifetimes: 0 = forever, otherwise the entity expires that long after it arrived.
import * as THREE from "three";

const SPHERE = new THREE.SphereGeometry(0.5, 32, 16);
const BOX = new THREE.BoxGeometry(1, 1, 1);
const CYLINDER = new THREE.CylinderGeometry(0.5, 0.5, 1, 24);
const CONE = new THREE.ConeGeometry(0.5, 1, 24);
const X_TO_Y = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), -Math.PI / 2);
const Z_TO_Y = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);

function setMaterial(material, color) {
  const c = color ?? { r: 1, g: 1, b: 1, a: 1 };
  material.color.setRGB(c.r, c.g, c.b);
  const a = c.a ?? 1;
  material.opacity = a;
  material.transparent = a < 1;
  material.depthWrite = a >= 1;
  material.visible = a > 0;
}

function basic() {
  return new THREE.MeshBasicMaterial({ side: THREE.FrontSide });
}

function setPose(object, pose) {
  const p = pose?.position ?? {};
  const q = pose?.orientation ?? {};
  object.position.set(p.x ?? 0, p.y ?? 0, p.z ?? 0);
  object.quaternion.set(q.x ?? 0, q.y ?? 0, q.z ?? 0, q.w ?? 1);
}

// A unit mesh posed, scaled to `size` and coloured: spheres (size = diameters) and cubes.
const scaled = (geometry) => ({
  make: () => new THREE.Mesh(geometry, basic()),
  update(mesh, s) {
    setPose(mesh, s.pose);
    mesh.scale.set(s.size?.x ?? 0, s.size?.y ?? 0, s.size?.z ?? 0);
    setMaterial(mesh.material, s.color);
  },
});

const BUILDERS = {
  spheres: scaled(SPHERE),
  cubes: scaled(BOX),
  cylinders: {
    // Foxglove cylinders stand along z; three's along y.
    make() {
      const group = new THREE.Group();
      const mesh = new THREE.Mesh(CYLINDER, basic());
      mesh.quaternion.copy(Z_TO_Y);
      group.add(mesh);
      return group;
    },
    update(group, s) {
      setPose(group, s.pose);
      const mesh = group.children[0];
      const scale = Math.max(s.bottom_scale ?? 1, s.top_scale ?? 1);
      mesh.scale.set((s.size?.x ?? 0) * scale, s.size?.z ?? 0, (s.size?.y ?? 0) * scale);
      setMaterial(mesh.material, s.color);
    },
  },
  arrows: {
    // Foxglove arrows point along +x of their pose: a shaft then a head.
    make() {
      const group = new THREE.Group();
      const material = basic();
      const shaft = new THREE.Mesh(CYLINDER, material);
      const head = new THREE.Mesh(CONE, material);
      shaft.quaternion.copy(X_TO_Y);
      head.quaternion.copy(X_TO_Y);
      group.add(shaft, head);
      return group;
    },
    update(group, s) {
      setPose(group, s.pose);
      const [shaft, head] = group.children;
      const length = s.shaft_length ?? 0;
      const headLength = s.head_length ?? 0;
      shaft.scale.set(s.shaft_diameter ?? 0, length, s.shaft_diameter ?? 0);
      shaft.position.set(length / 2, 0, 0);
      head.scale.set(s.head_diameter ?? 0, headLength, s.head_diameter ?? 0);
      head.position.set(length + headLength / 2, 0, 0);
      setMaterial(shaft.material, s.color);
    },
  },
  lines: {
    make: () => new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial()),
    update(line, s) {
      const kinds = [THREE.Line, THREE.LineLoop, THREE.LineSegments];
      const kind = kinds[s.type ?? 0] ?? THREE.Line;
      if (!(line instanceof kind) || line.constructor !== kind) {
        // A different line type: rebuilt by the caller (returning false).
        return false;
      }
      setPose(line, s.pose);
      const pts = s.points ?? [];
      const positions = new Float32Array(pts.length * 3);
      pts.forEach((p, i) => positions.set([p.x ?? 0, p.y ?? 0, p.z ?? 0], i * 3));
      line.geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
      const colors = s.colors ?? [];
      if (colors.length === pts.length && pts.length > 0) {
        const rgb = new Float32Array(pts.length * 3);
        colors.forEach((c, i) => rgb.set([c.r, c.g, c.b], i * 3));
        line.geometry.setAttribute("color", new THREE.BufferAttribute(rgb, 3));
        line.material.vertexColors = true;
      } else {
        line.geometry.deleteAttribute("color");
        line.material.vertexColors = false;
      }
      line.geometry.computeBoundingSphere();
      setMaterial(line.material, s.color);
      return true;
    },
    makeFor(s) {
      const kinds = [THREE.Line, THREE.LineLoop, THREE.LineSegments];
      const Kind = kinds[s.type ?? 0] ?? THREE.Line;
      return new Kind(new THREE.BufferGeometry(), new THREE.LineBasicMaterial());
    },
  },
  texts: {
    make() {
      const canvas = document.createElement("canvas");
      canvas.width = 512;
      canvas.height = 128;
      const texture = new THREE.CanvasTexture(canvas);
      const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, transparent: true }));
      sprite.userData.canvas = canvas;
      return sprite;
    },
    update(sprite, s) {
      setPose(sprite, s.pose);
      const canvas = sprite.userData.canvas;
      const ctx = canvas.getContext("2d");
      const c = s.color ?? { r: 1, g: 1, b: 1, a: 1 };
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      ctx.font = "64px sans-serif";
      ctx.textBaseline = "middle";
      ctx.fillStyle = `rgba(${c.r * 255}, ${c.g * 255}, ${c.b * 255}, 1)`;
      ctx.fillText(s.text ?? "", 8, canvas.height / 2);
      sprite.material.map.needsUpdate = true;
      sprite.material.opacity = c.a ?? 1;
      const height = s.font_size ?? 0.05;
      sprite.scale.set(height * 4, height, 1);
      return true;
    },
  },
};

const KINDS = Object.keys(BUILDERS);

/** The AR scene: entities by id under `root`. */
export class SceneModel {
  constructor(root) {
    this.root = root;
    this.entities = new Map(); // id -> {group, expires, parts: {kind: [objects]}, source}
  }

  get size() {
    return this.entities.size;
  }

  clear() {
    for (const id of [...this.entities.keys()]) this.remove(id);
  }

  remove(id) {
    const entry = this.entities.get(id);
    if (!entry) return;
    this.root.remove(entry.group);
    entry.group.traverse((o) => {
      if (o.material) {
        o.material.map?.dispose();
        o.material.dispose();
      }
      if (o.geometry && ![SPHERE, BOX, CYLINDER, CONE].includes(o.geometry)) o.geometry.dispose();
    });
    this.entities.delete(id);
  }

  /** Apply one SceneUpdate (a parsed JSON object); `nowMs` for lifetimes. */
  apply(update, nowMs) {
    for (const deletion of update.deletions ?? []) {
      if (deletion.type === 1) this.clear();
      else this.remove(deletion.id ?? "");
    }
    for (const entity of update.entities ?? []) this.upsert(entity, nowMs);
  }

  upsert(entity, nowMs) {
    const id = entity.id ?? "";
    let entry = this.entities.get(id);
    if (!entry) {
      const group = new THREE.Group();
      group.name = id;
      entry = { group, parts: Object.fromEntries(KINDS.map((k) => [k, []])), expires: Infinity };
      this.entities.set(id, entry);
      this.root.add(group);
    }
    const life = entity.lifetime ?? {};
    const lifeMs = (life.sec ?? 0) * 1e3 + (life.nsec ?? 0) / 1e6;
    entry.expires = lifeMs > 0 ? nowMs + lifeMs : Infinity;
    entry.source = entity;
    for (const kind of KINDS) {
      const wanted = entity[kind] ?? [];
      const have = entry.parts[kind];
      const builder = BUILDERS[kind];
      for (let i = 0; i < wanted.length; i++) {
        let object = have[i];
        if (!object) {
          object = builder.makeFor ? builder.makeFor(wanted[i]) : builder.make();
          have[i] = object;
          entry.group.add(object);
        }
        if (builder.update(object, wanted[i]) === false) {
          entry.group.remove(object);
          object.geometry?.dispose();
          object = builder.makeFor(wanted[i]);
          have[i] = object;
          entry.group.add(object);
          builder.update(object, wanted[i]);
        }
      }
      while (have.length > wanted.length) {
        const object = have.pop();
        entry.group.remove(object);
        object.traverse((o) => o.material?.dispose());
      }
    }
  }

  /** Drop entities whose lifetime ran out. */
  expire(nowMs) {
    for (const [id, entry] of this.entities) if (entry.expires <= nowMs) this.remove(id);
  }

  /** The world position of primitive `index` (negative counts from the end) of `kind`. */
  worldPosition(id, kind = "spheres", index = -1) {
    const entry = this.entities.get(id);
    const parts = entry?.parts[kind];
    if (!parts || parts.length === 0) return null;
    const object = parts[index < 0 ? parts.length + index : index];
    if (!object) return null;
    return object.getWorldPosition(new THREE.Vector3());
  }
}
