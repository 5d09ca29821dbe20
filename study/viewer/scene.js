// The walkopt episode viewer, 4 of 6: the three.js scene, one lane per episode (its ground,
// robot and torso trail), side by side.
(function (view) {
  'use strict';

  const palette = [0xd1495b, 0x00798c, 0xedae49, 0x30638e, 0x66a182, 0x8d5a97, 0xe07a5f, 0x3d405b];

  // Lanes far enough apart that no robot walks into the next one.
  function laneSpacingFor(episodes) {
    let laneSpacing = 0.7;
    episodes.forEach(function (ep) {
      let ymin = Infinity, ymax = -Infinity;
      for (let f = 0; f < ep.frames; ++f) {
        const y = ep.torso(f)[1];
        ymin = Math.min(ymin, y);
        ymax = Math.max(ymax, y);
      }
      laneSpacing = Math.max(laneSpacing, ymax - ymin + 0.5);
    });
    return laneSpacing;
  }

  // Gives each episode its color, lane, robot and trail, and adds the lane to the scene.
  function addLane(scene, ep, i, laneSpacing) {
    ep.color = palette[i % palette.length];
    ep.lane = new THREE.Group();
    let xmin = Infinity, xmax = -Infinity;
    for (let f = 0; f < ep.frames; ++f) {
      const x = ep.torso(f)[0];
      xmin = Math.min(xmin, x);
      xmax = Math.max(xmax, x);
    }
    const y0 = ep.torso(0)[1];
    // A course is drawn whole, to its finish, wherever the robot stopped.
    const profile = ep.meta.terrain.profile || [];
    if (profile.length) xmax = Math.max(xmax, profile[profile.length - 1][0]);
    const strip = view.terrainStrip(ep.meta.terrain, Math.floor(xmin - 1), Math.ceil(xmax + 1.5),
      laneSpacing - 0.05);
    strip.position.y = y0;
    ep.lane.add(strip);
    ep.robot = view.buildRobot(ep.model);
    ep.lane.add(ep.robot.root);
    const trail = new Float32Array(ep.frames * 3);
    for (let f = 0; f < ep.frames; ++f) trail.set(ep.torso(f), f * 3);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(trail, 3));
    ep.trail = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: ep.color }));
    ep.lane.add(ep.trail);
    scene.add(ep.lane);
  }

  // The renderer in #scene, lights, camera and orbit controls, and the episodes' lanes.
  view.buildScene = function (episodes) {
    const container = document.getElementById('scene');
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(window.innerWidth, window.innerHeight);
    container.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xdfe6ee);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f96, 0.75));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(-2, -3, 5);
    scene.add(sun);
    const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.01,
      500);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.enableDamping = false;
    const laneSpacing = laneSpacingFor(episodes);
    episodes.forEach(function (ep, i) { addLane(scene, ep, i, laneSpacing); });
    return { renderer: renderer, scene: scene, camera: camera, controls: controls,
      laneSpacing: laneSpacing };
  };
})(window.walkoptView = window.walkoptView || {});
