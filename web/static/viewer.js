// The 3D view of an identified robot: its URDF drawn with three.js and urdf-loader, orbit
// controls, a slider per revolute joint, and each photo's camera as a frustum.
import { THREE, OrbitControls, URDFLoader } from './vendor.js';

const BACKGROUND = 0xf4f5f7;

export class RobotViewer {
  constructor(container, slidersBox) {
    this.container = container;
    this.slidersBox = slidersBox;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, 4, 3);
    this.scene.add(sun);
    this.scene.add(new THREE.GridHelper(2, 20, 0x9aa3ad, 0xd0d5db));
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
    this.camera.position.set(1.2, 1.0, 1.2);
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.replaceChildren(this.renderer.domElement);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    this.robot = null;
    this.frustums = new THREE.Group();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const width = this.container.clientWidth || 320;
    const height = Math.max(240, Math.round(width * 0.75));
    this.renderer.setSize(width, height);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  // `answer` is an identify answer: its `joint_states` set the joints and its `photos` give
  // the cameras. URDF is z-up; three.js is y-up, hence the turn of the whole robot frame.
  show(urdfText, answer) {
    if (this.robot) this.scene.remove(this.robot.parent);
    const robot = new URDFLoader().parse(urdfText);
    const frame = new THREE.Group();
    frame.rotation.x = -Math.PI / 2;
    frame.add(robot);
    this.frustums = new THREE.Group();
    frame.add(this.frustums);
    this.scene.add(frame);
    this.robot = robot;
    // Sliders are labelled with the serial a person reads on the module.
    this.labels = {};
    for (const module of answer.modules || []) {
      if (module.joint) this.labels[module.joint.name] = module.serial;
    }
    for (const [name, value] of Object.entries(answer.joint_states || {})) {
      if (robot.joints[name]) robot.joints[name].setJointValue(value);
    }
    for (const photo of answer.photos || []) {
      if (photo.camera_in_base) this.frustums.add(frustum(photo));
    }
    this.sliders();
    frame.updateMatrixWorld(true);
    this.frame(frame);
    this.render();
  }

  // One slider per revolute joint, within its limits, starting at the identified angle.
  sliders() {
    this.slidersBox.replaceChildren();
    for (const joint of Object.values(this.robot.joints)) {
      if (joint.jointType !== 'revolute' && joint.jointType !== 'continuous') continue;
      const lower = joint.jointType === 'continuous' ? -Math.PI : joint.limit.lower;
      const upper = joint.jointType === 'continuous' ? Math.PI : joint.limit.upper;
      const input = document.createElement('input');
      Object.assign(input, { type: 'range', min: lower, max: upper, step: 0.001 });
      input.value = joint.angle;
      input.dataset.joint = joint.name;
      const shown = document.createElement('output');
      shown.textContent = degrees(joint.angle);
      input.addEventListener('input', () => {
        joint.setJointValue(Number(input.value));
        shown.textContent = degrees(joint.angle);
        this.render();
      });
      const label = document.createElement('label');
      label.append(this.labels[joint.name] || joint.name, input, shown);
      this.slidersBox.append(label);
    }
  }

  // Aims the orbit camera at the robot and the photos' cameras, from a distance that shows all.
  frame(everything) {
    const box = new THREE.Box3().setFromObject(everything);
    if (box.isEmpty()) return;
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length();
    this.controls.target.copy(centre);
    this.camera.position.copy(centre).add(new THREE.Vector3(0.9, 0.6, 0.9).multiplyScalar(size));
    this.camera.near = size / 100;
    this.camera.far = size * 100;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  // The angle of a joint now (for tests and the page's own checks).
  jointValue(name) {
    return this.robot?.joints[name]?.angle;
  }
}

// A photo's camera as a pyramid from its centre to the image corners at a fixed depth, in the
// robot's base frame. Camera frame as in the API: x right, y down, z forward (OpenCV).
function frustum(photo) {
  const { xyz, rpy } = photo.camera_in_base;
  const { width, height, fx, fy } = photo.camera;
  const depth = 0.12;
  const x = (width / 2 / fx) * depth;
  const y = (height / 2 / fy) * depth;
  const corners = [[-x, -y], [x, -y], [x, y], [-x, y]].map(([a, b]) => new THREE.Vector3(a, b, depth));
  const o = new THREE.Vector3();
  const points = [];
  for (let i = 0; i < 4; i++) points.push(o, corners[i], corners[i], corners[(i + 1) % 4]);
  const geometry = new THREE.BufferGeometry().setFromPoints(points);
  const lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0xd9480f }));
  lines.position.set(...xyz);
  // URDF's rpy: fixed axes x, then y, then z, which is three.js's intrinsic order 'ZYX'.
  lines.rotation.set(rpy[0], rpy[1], rpy[2], 'ZYX');
  lines.name = `photo ${photo.photo}`;
  return lines;
}

function degrees(radians) {
  return `${((radians * 180) / Math.PI).toFixed(1)}°`;
}
