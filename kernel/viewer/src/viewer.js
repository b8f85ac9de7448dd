// The replay viewer that `skillforge view` bundles into a self-contained page (docs/viewer.md).
// Each <section class="replay"> of the page holds a replay as JSON; this draws it with three.js
// and gives it controls: play/pause, speed, a scrub bar, the experiment (segment), and a camera
// that orbits with the mouse. Field coordinates as SkillForge's: x forward, y left, z up, metres.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const MM = 1000;
const QUATERNION_SCALE = 10000;
const ROBOT_COLOUR = 0x2f62d8;
const ROBOT_LEFT_COLOUR = 0x4a7cf0;
const ROBOT_RIGHT_COLOUR = 0x2449a8;
const BALL_COLOUR = 0xff7a1a;

// One frame of the replay's compact encoding, decoded.
function decodeFrame(row, bodyCount) {
  const bodies = [];
  for (let b = 0; b < bodyCount && 4 + 7 * b < row.length; ++b) {
    const k = 4 + 7 * b;
    bodies.push({
      position: new THREE.Vector3(row[k] / MM, row[k + 1] / MM, row[k + 2] / MM),
      quaternion: new THREE.Quaternion(row[k + 4], row[k + 5], row[k + 6], row[k + 3]).normalize(),
    });
  }
  return { time: row[0] / 1000, ball: new THREE.Vector3(row[1] / MM, row[2] / MM, row[3] / MM), bodies };
}

function fieldLines(field) {
  const L = field.half_length_m, W = field.half_width_m;
  const points = [];
  const segment = (x0, y0, x1, y1) => points.push(new THREE.Vector3(x0, y0, 0.003), new THREE.Vector3(x1, y1, 0.003));
  const rectangle = (x0, y0, x1, y1) => {
    segment(x0, y0, x1, y0); segment(x1, y0, x1, y1); segment(x1, y1, x0, y1); segment(x0, y1, x0, y0);
  };
  rectangle(-L, -W, L, W);
  segment(0, -W, 0, W);
  for (const side of [-1, 1]) rectangle(side * L, -1.95, side * (L - 1.8), 1.95);  // penalty areas
  const circle = 64;
  for (let i = 0; i < circle; ++i) {
    const a0 = (2 * Math.PI * i) / circle, a1 = (2 * Math.PI * (i + 1)) / circle;
    segment(2 * Math.cos(a0), 2 * Math.sin(a0), 2 * Math.cos(a1), 2 * Math.sin(a1));
  }
  const geometry = new THREE.BufferGeometry().setFromPoints(points);
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0xffffff }));
}

function goals(field) {
  const group = new THREE.Group();
  const material = new THREE.MeshLambertMaterial({ color: 0xf2f2f2 });
  for (const side of [-1, 1]) {
    for (const y of [-1.05, 1.05]) {
      const post = new THREE.Mesh(new THREE.CylinderGeometry(0.05, 0.05, 0.8, 12), material);
      post.rotation.x = Math.PI / 2;
      post.position.set(side * field.half_length_m, y, 0.4);
      group.add(post);
    }
    const bar = new THREE.Mesh(new THREE.BoxGeometry(0.1, 2.2, 0.1), material);
    bar.position.set(side * field.half_length_m, 0, 0.8);
    group.add(bar);
  }
  return group;
}

function bodyMesh(body, material) {
  const group = new THREE.Group();
  for (const shape of body.shapes) {
    const geometry = shape.kind === 'box'
      ? new THREE.BoxGeometry(shape.size_m[0], shape.size_m[1], shape.size_m[2])
      : new THREE.SphereGeometry(shape.size_m, 20, 14);
    const mesh = new THREE.Mesh(geometry, material);
    mesh.position.set(shape.centre_m[0], shape.centre_m[1], shape.centre_m[2]);
    group.add(mesh);
  }
  return group;
}

function planObjects(plan) {
  const group = new THREE.Group();
  const red = new THREE.MeshLambertMaterial({ color: 0xd23c3c, transparent: true, opacity: 0.85 });
  for (const o of plan.obstacles) {
    const cylinder = new THREE.Mesh(new THREE.CylinderGeometry(o.radius_m, o.radius_m, 0.5, 32), red);
    cylinder.rotation.x = Math.PI / 2;
    cylinder.position.set(o.x_m, o.y_m, 0.25);
    group.add(cylinder);
    if (o.influence_m > 0) {  // where the planner's obstacle penalty reaches
      const disc = new THREE.Mesh(new THREE.CircleGeometry(o.influence_m, 48),
        new THREE.MeshBasicMaterial({ color: 0xd23c3c, transparent: true, opacity: 0.18, depthWrite: false }));
      disc.position.set(o.x_m, o.y_m, 0.006);
      group.add(disc);
    }
  }
  const path = plan.path.map((p) => new THREE.Vector3(p[0], p[1], 0.02));
  if (path.length > 1) {
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(path),
      new THREE.LineBasicMaterial({ color: 0xffe14d }));
    group.add(line);
  }
  const [gx, gy, gh] = plan.goal;
  const arrow = new THREE.ArrowHelper(
    new THREE.Vector3(Math.cos((gh * Math.PI) / 180), Math.sin((gh * Math.PI) / 180), 0),
    new THREE.Vector3(gx, gy, 0.03), 0.5, 0x1fd27a, 0.15, 0.1);
  group.add(arrow);
  return group;
}

class ReplayView {
  constructor(section) {
    this.section = section;
    this.replay = JSON.parse(section.querySelector('script.replay-data').textContent);
    this.frames = this.replay.frames.map((row) => decodeFrame(row, this.replay.bodies.length));
    this.segments = this.replay.segments.length ? this.replay.segments : [{ first_frame: 0, label: 'replay' }];
    this.segment = 0;
    this.frame = 0;
    this.playing = false;
    this.speed = 1;
    this.clock = 0;  // seconds into the segment while playing
    this.buildScene();
    this.buildControls();
    this.showFrame(this.segmentStart());
    new ResizeObserver(() => this.resize()).observe(this.canvasBox);
    this.resize();
    const tick = (now) => {
      if (this.playing) this.advance((now - (this.lastTick ?? now)) / 1000);
      this.lastTick = now;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  segmentStart() { return this.segments[this.segment].first_frame; }
  segmentEnd() {  // one past the segment's last frame
    return this.segment + 1 < this.segments.length ? this.segments[this.segment + 1].first_frame : this.frames.length;
  }

  buildScene() {
    this.canvasBox = this.section.querySelector('.canvas-box');
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.canvasBox.appendChild(this.renderer.domElement);
    const scene = (this.scene = new THREE.Scene());
    scene.background = new THREE.Color(0xdfe6ee);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x335533, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(3, -4, 8);
    scene.add(sun);
    const field = this.replay.field;
    const grass = new THREE.Mesh(new THREE.PlaneGeometry(2 * field.half_length_m + 2, 2 * field.half_width_m + 2),
      new THREE.MeshLambertMaterial({ color: 0x3f8f3f }));
    scene.add(grass, fieldLines(field), goals(field));
    if (this.replay.plan) scene.add(planObjects(this.replay.plan));

    // The robot's left side a little lighter than its right, so the legs can be told apart.
    const materials = {
      l: new THREE.MeshLambertMaterial({ color: ROBOT_LEFT_COLOUR }),
      r: new THREE.MeshLambertMaterial({ color: ROBOT_RIGHT_COLOUR }),
      centre: new THREE.MeshLambertMaterial({ color: ROBOT_COLOUR }),
    };
    this.bodies = this.replay.bodies.map((b) => {
      const mesh = bodyMesh(b, materials[b.name[0]] ?? materials.centre);
      scene.add(mesh);
      return mesh;
    });
    this.ball = new THREE.Mesh(new THREE.SphereGeometry(this.replay.ball_radius_m, 24, 16),
      new THREE.MeshLambertMaterial({ color: BALL_COLOUR }));
    scene.add(this.ball);
    this.trailGeometry = new THREE.BufferGeometry();
    this.trail = new THREE.Line(this.trailGeometry, new THREE.LineBasicMaterial({ color: 0xffb070 }));
    scene.add(this.trail);

    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 200);
    this.camera.up.set(0, 0, 1);
    const first = this.frames[this.segmentStart()] ?? decodeFrame([0, 0, 0, 0], 0);
    const target = first.bodies.length ? first.bodies[0].position.clone() : first.ball.clone();
    if (this.replay.plan) {
      const xs = this.replay.plan.path.map((p) => p[0]), ys = this.replay.plan.path.map((p) => p[1]);
      target.set((Math.min(...xs) + Math.max(...xs)) / 2, (Math.min(...ys) + Math.max(...ys)) / 2, 0);
      const span = Math.max(2, Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
      this.camera.position.set(target.x - 0.2 * span, target.y - 1.2 * span, 1.2 * span);
    } else {
      target.z = 0.25;
      this.camera.position.set(target.x + 0.8, target.y - 1.1, 0.6);
    }
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(target);
    this.controls.addEventListener('change', () => this.render());
    this.controls.update();
  }

  buildControls() {
    const $ = (selector) => this.section.querySelector(selector);
    this.playButton = $('.play');
    this.speedSelect = $('.speed');
    this.scrub = $('.scrub');
    this.timeLabel = $('.time');
    this.segmentSelect = $('.segment');
    for (const [k, s] of this.segments.entries()) this.segmentSelect.add(new Option(s.label, String(k)));
    this.segmentSelect.hidden = this.segments.length < 2;
    this.playButton.addEventListener('click', () => this.setPlaying(!this.playing));
    this.speedSelect.addEventListener('change', () => { this.speed = Number(this.speedSelect.value); });
    this.scrub.addEventListener('input', () => {
      this.clock = (Number(this.scrub.value) - this.segmentStart()) * this.replay.cycle_s;
      this.showFrame(Number(this.scrub.value));
    });
    this.segmentSelect.addEventListener('change', () => {
      this.segment = Number(this.segmentSelect.value);
      this.clock = 0;
      this.showFrame(this.segmentStart());
    });
  }

  setPlaying(playing) {
    if (playing && this.frame >= this.segmentEnd() - 1) this.clock = 0;  // play again from the start
    this.playing = playing;
    this.playButton.textContent = playing ? 'Pause' : 'Play';
  }

  advance(dt) {
    this.clock += dt * this.speed;
    const k = this.segmentStart() + Math.floor(this.clock / this.replay.cycle_s);
    if (k >= this.segmentEnd() - 1) {
      this.showFrame(this.segmentEnd() - 1);
      this.setPlaying(false);
    } else if (k !== this.frame) {
      this.showFrame(k);
    }
  }

  showFrame(k) {
    if (!this.frames.length) return;
    this.frame = Math.max(this.segmentStart(), Math.min(k, this.segmentEnd() - 1));
    const f = this.frames[this.frame];
    f.bodies.forEach((pose, b) => {
      this.bodies[b].position.copy(pose.position);
      this.bodies[b].quaternion.copy(pose.quaternion);
    });
    this.ball.position.copy(f.ball);
    const trail = [];
    for (let i = this.segmentStart(); i <= this.frame; ++i) trail.push(this.frames[i].ball.clone().setZ(0.005));
    this.trailGeometry.setFromPoints(trail);
    this.scrub.min = String(this.segmentStart());
    this.scrub.max = String(this.segmentEnd() - 1);
    this.scrub.value = String(this.frame);
    const end = this.frames[this.segmentEnd() - 1].time;
    this.timeLabel.textContent = `${f.time.toFixed(2)} s / ${end.toFixed(2)} s`;
    this.render();
  }

  resize() {
    const width = this.canvasBox.clientWidth, height = this.canvasBox.clientHeight;
    if (!width || !height) return;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }
}

export const views = [];
for (const section of document.querySelectorAll('section.replay')) views.push(new ReplayView(section));
