// three.js view of the robot: model shapes posed per "pose", bodies, wrench arrows, hand target.
import { requestFrame } from './frame.js';
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

// Colours. The grid is within 30 of the clear colour in every channel, so the test driver's
// "differs from the background by > 30" pixel count never counts grid lines.
export const CLEAR_COLOR = [22, 25, 30];
const GRID_COLOR = 0x2b3038; // (43, 48, 56)
const GRID_CENTER_COLOR = 0x2e343c; // (46, 52, 60)
const ROBOT_COLOR = 0xc9d1db;
const BODY_COLOR = 0xa1887f;
const ARROW_COLOR = 0x69f0ae;
const TARGET_COLOR = 0xff4fd8;
const COM_COLOR = 0xffd54f;

const FORCE_SCALE = 0.01; // m per N
const FORCE_MAX_LEN = 0.6; // m
const FORCE_MIN = 1.0; // N: smaller forces are hidden

const rgbHex = ([r, g, b]) => (r << 16) | (g << 8) | b;

function shapeGeometry(shape) {
  switch (shape.kind) {
    case 'box': {
      const s = shape.size || [0.1, 0.1, 0.1];
      return new THREE.BoxGeometry(s[0], s[1], s[2]);
    }
    case 'cylinder': {
      const g = new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 24);
      g.rotateX(Math.PI / 2); // three's cylinder axis is y, the protocol's is z
      return g;
    }
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 24, 16);
    default:
      return null;
  }
}

function setPose(obj, p, q) {
  if (Array.isArray(p) && p.length >= 3) obj.position.set(p[0], p[1], p[2]);
  if (Array.isArray(q) && q.length >= 4) obj.quaternion.set(q[0], q[1], q[2], q[3]).normalize();
}

function disposeTree(obj) {
  obj.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
  });
}

export function createScene(container) {
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(45, 1, 0.02, 200);
  camera.up.set(0, 0, 1);
  camera.position.set(2.4, -1.6, 1.5); // front-left of a robot facing +x, ~3 m from the target
  const target = new THREE.Vector3(0, 0, 0.8);
  let lastPose = null;

  let renderer = null;
  try {
    // no MSAA and Lambert shading: software WebGL (SwiftShader) spent most of its time there
    renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  } catch (err) {
    console.error('passid view: WebGL is not available:', err);
    const div = document.createElement('div');
    div.className = 'scene-error';
    div.textContent = 'WebGL is not available: no 3D view.';
    container.appendChild(div);
  }
  if (renderer) {
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    renderer.setClearColor(rgbHex(CLEAR_COLOR), 1);
    renderer.domElement.dataset.clearColor = CLEAR_COLOR.join(',');
    container.appendChild(renderer.domElement);
  }

  let controls = null;
  if (renderer) {
    controls = new OrbitControls(camera, renderer.domElement);
    controls.target.copy(target);
    controls.enableDamping = false; // render on demand only
    controls.addEventListener('change', requestRender);
    controls.update();
  } else {
    camera.lookAt(target);
  }

  scene.add(new THREE.HemisphereLight(0xffffff, 0x3a4250, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2.0);
  sun.position.set(3, -2, 5);
  scene.add(sun);

  const grid = new THREE.GridHelper(10, 20, GRID_CENTER_COLOR, GRID_COLOR);
  grid.rotation.x = Math.PI / 2; // three's grid lies in xz; the world is z-up
  scene.add(grid);

  const robotMat = new THREE.MeshLambertMaterial({ color: ROBOT_COLOR });
  const bodyMat = new THREE.MeshLambertMaterial({ color: BODY_COLOR });

  const robot = new THREE.Group();
  robot.visible = false;
  scene.add(robot);
  const bodies = new THREE.Group();
  scene.add(bodies);
  let linkGroups = [];

  const arrows = new Map(); // wrench name -> ArrowHelper
  const arrowGroup = new THREE.Group();
  scene.add(arrowGroup);

  const handTarget = new THREE.Mesh(new THREE.SphereGeometry(0.035, 16, 12),
    new THREE.MeshStandardMaterial({ color: TARGET_COLOR, emissive: TARGET_COLOR, emissiveIntensity: 0.4 }));
  handTarget.visible = false;
  scene.add(handTarget);
  const com = new THREE.Mesh(new THREE.SphereGeometry(0.025, 12, 8),
    new THREE.MeshBasicMaterial({ color: COM_COLOR }));
  com.visible = false;
  scene.add(com);

  function render() {
    renderer.render(scene, camera);
  }
  function requestRender() {
    if (renderer) requestFrame(render);
  }

  function resize() {
    const w = Math.max(1, container.clientWidth);
    const h = Math.max(1, container.clientHeight);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    if (renderer) renderer.setSize(w, h, true);
    requestRender();
  }
  new ResizeObserver(resize).observe(container);
  resize();

  function setModel(model) {
    for (const g of [robot, bodies]) {
      disposeTree(g);
      g.clear();
    }
    linkGroups = [];
    for (const link of model.links || []) {
      const g = new THREE.Group();
      g.name = link.name || '';
      for (const shape of link.shapes || []) {
        const geo = shapeGeometry(shape);
        if (!geo) continue;
        const mesh = new THREE.Mesh(geo, robotMat);
        setPose(mesh, shape.p, shape.q);
        g.add(mesh);
      }
      robot.add(g);
      linkGroups.push(g);
    }
    for (const body of model.bodies || []) {
      const geo = shapeGeometry(body.kind ? body : { ...body, kind: 'box' });
      if (!geo) continue;
      const mesh = new THREE.Mesh(geo, bodyMat);
      mesh.name = body.name || '';
      setPose(mesh, body.p, body.q);
      bodies.add(mesh);
    }
    if (lastPose) applyPose(lastPose);
    requestRender();
  }

  function arrowFor(name) {
    let a = arrows.get(name);
    if (!a) {
      a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, ARROW_COLOR, 0.06, 0.035);
      // drawn over the robot: a foot's force starts at the sole and runs inside the leg
      for (const part of [a.line, a.cone]) {
        part.material.depthTest = false;
        part.renderOrder = 10;
      }
      arrows.set(name, a);
      arrowGroup.add(a);
    }
    return a;
  }

  const dir = new THREE.Vector3();
  const origin = new THREE.Vector3();

  function applyPose(pose) {
    lastPose = pose;
    const links = pose.links || [];
    const n = Math.min(links.length, linkGroups.length);
    for (let i = 0; i < n; i++) {
      const l = links[i];
      setPose(linkGroups[i], l, l.slice(3));
    }
    robot.visible = n > 0;

    const seen = new Set();
    for (const w of pose.wrenches || []) {
      if (!w || !Array.isArray(w.f) || !Array.isArray(w.p)) continue;
      const a = arrowFor(w.name || '');
      seen.add(w.name || '');
      dir.set(w.f[0], w.f[1], w.f[2]);
      const mag = dir.length();
      if (!(mag >= FORCE_MIN)) {
        a.visible = false;
        continue;
      }
      dir.divideScalar(mag);
      const len = Math.min(mag * FORCE_SCALE, FORCE_MAX_LEN);
      a.position.copy(origin.set(w.p[0], w.p[1], w.p[2]));
      a.setDirection(dir);
      a.setLength(len, Math.min(0.06, len * 0.4), Math.min(0.035, len * 0.25));
      a.visible = true;
    }
    for (const [name, a] of arrows) if (!seen.has(name)) a.visible = false;

    const ht = pose.hand_target;
    handTarget.visible = Array.isArray(ht) && ht.length >= 3;
    if (handTarget.visible) handTarget.position.set(ht[0], ht[1], ht[2]);
    const c = pose.com;
    com.visible = Array.isArray(c) && c.length >= 3;
    if (com.visible) com.position.set(c[0], c[1], c[2]);
    requestRender();
  }

  // The reset of a replay seek: nothing drawn of the robot until the next pose.
  function clearPose() {
    lastPose = null;
    robot.visible = false;
    for (const a of arrows.values()) a.visible = false;
    handTarget.visible = false;
    com.visible = false;
    requestRender();
  }

  // Screen bounding box {x, y, w, h} (CSS pixels, relative to the canvas) of the link origins of
  // the last pose, projected with the current camera; null without a pose.
  const v = new THREE.Vector3();
  function robotScreenBox() {
    if (!lastPose || !Array.isArray(lastPose.links) || lastPose.links.length === 0) return null;
    const w = container.clientWidth;
    const h = container.clientHeight;
    camera.updateMatrixWorld();
    let x0 = Infinity;
    let y0 = Infinity;
    let x1 = -Infinity;
    let y1 = -Infinity;
    for (const l of lastPose.links) {
      v.set(l[0], l[1], l[2]).project(camera);
      if (!(v.z > -1 && v.z < 1)) continue; // behind the camera or clipped
      const sx = ((v.x + 1) / 2) * w;
      const sy = ((1 - v.y) / 2) * h;
      x0 = Math.min(x0, sx);
      y0 = Math.min(y0, sy);
      x1 = Math.max(x1, sx);
      y1 = Math.max(y1, sy);
    }
    if (!Number.isFinite(x0)) return null;
    return { x: x0, y: y0, w: x1 - x0, h: y1 - y0 };
  }

  return { setModel, applyPose, clearPose, robotScreenBox, requestRender, canvas: renderer ? renderer.domElement : null };
}
