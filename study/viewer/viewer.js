// The walkopt episode viewer: decodes the recording `study view` inlined into the page and
// replays it with three.js (r111, Debian's libjs-three). Ground frame: x forward, y left, z up.
(function () {
  'use strict';

  const status = document.getElementById('status');
  const data = JSON.parse(document.getElementById('walkopt-data').textContent);
  THREE.Object3D.DefaultUp.set(0, 0, 1);

  // --- recording ---------------------------------------------------------------------------

  // Poses are per-channel differences of integers in 1 / pose_scale units (study/view_json.cc).
  function decodeEpisode(e) {
    const model = data.models[e.model];
    const bodies = model.bodies.length;
    const width = bodies * 7;
    const frames = e.frames;
    const poses = new Float64Array(frames * width);
    const sum = new Array(width).fill(0);
    for (let f = 0; f < frames; ++f) {
      for (let k = 0; k < width; ++k) {
        sum[k] += e.poses[f * width + k];
        poses[f * width + k] = sum[k] / data.pose_scale;
      }
    }
    const spheres = model.spheres.length;
    const contacts = new Uint8Array(frames * spheres);
    e.contacts.forEach(function (flips, s) {
      let on = 0;
      let from = 0;
      flips.concat([frames]).forEach(function (to) {
        for (let f = from; f < to; ++f) contacts[f * spheres + s] = on;
        from = to;
        on = 1 - on;
      });
    });
    const tick = e.control_tick;
    return {
      meta: e, model: model, bodies: bodies, frames: frames, poses: poses, contacts: contacts,
      tick: tick, duration: (frames - 1) * tick,
      torso: function (f) { const o = f * width; return [poses[o], poses[o + 1], poses[o + 2]]; },
    };
  }

  const episodes = data.episodes.map(decodeEpisode);

  // --- scene -------------------------------------------------------------------------------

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
  const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.01, 500);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;

  const palette = [0xd1495b, 0x00798c, 0xedae49, 0x30638e, 0x66a182, 0x8d5a97, 0xe07a5f, 0x3d405b];

  // Green-grey checker on flat ground, sand on a ramp.
  function checkerTexture(repeatX, repeatY, sloped) {
    const light = sloped ? [236, 222, 196, 255] : [214, 219, 206, 255];
    const dark = sloped ? [206, 184, 146, 255] : [178, 186, 170, 255];
    const pixels = new Uint8Array(light.concat(dark, dark, light));
    const t = new THREE.DataTexture(pixels, 2, 2, THREE.RGBAFormat);
    t.wrapS = t.wrapT = THREE.RepeatWrapping;
    t.magFilter = THREE.NearestFilter;
    t.repeat.set(repeatX, repeatY);
    t.needsUpdate = true;
    return t;
  }

  // A strip of ground of one lane: flat; flat up to the ramp's start and uphill after it; or a
  // course's faces between its profile's vertices (the first extended back, the last ahead).
  function terrainStrip(terrain, x0, x1, width) {
    const group = new THREE.Group();
    const cell = 0.5;  // one checker period: 0.25 m squares
    // The face from x = from to x = to, rising at `angle`, through height z0 at x = from.
    function plane(from, to, angle, z0) {
      const run = to - from;
      if (run <= 0) return;
      const length = run / Math.cos(angle);
      const mesh = new THREE.Mesh(
          new THREE.PlaneBufferGeometry(length, width),
          new THREE.MeshLambertMaterial(
              {map: checkerTexture(length / cell, width / cell, angle !== 0)}));
      mesh.position.set(from + run / 2, 0, z0 + run / 2 * Math.tan(angle));
      mesh.rotation.y = -angle;
      group.add(mesh);
    }
    const profile = terrain.profile || [];
    if (profile.length >= 2) {
      for (let k = 0; k + 1 < profile.length; ++k) {
        const a = profile[k], b = profile[k + 1];
        const angle = Math.atan2(b[1] - a[1], b[0] - a[0]);
        const from = k === 0 ? Math.min(x0, a[0]) : a[0];
        const to = k + 2 === profile.length ? Math.max(x1, b[0]) : b[0];
        plane(from, to, angle, a[1] + (from - a[0]) * Math.tan(angle));
      }
    } else if (terrain.type === 'ramp') {
      const start = terrain.ramp_start_x;
      const angle = terrain.ramp_angle_deg * Math.PI / 180;
      plane(x0, Math.min(start, x1), 0, 0);
      const from = Math.max(start, x0);
      plane(from, x1, angle, (from - start) * Math.tan(angle));
    } else {
      plane(x0, x1, 0, 0);
    }
    return group;
  }

  function sideColor(name) {
    if (/^[Ll]/.test(name)) return 0x5a7fb5;
    if (/^[Rr]/.test(name)) return 0xc9874a;
    return 0x9aa3ad;
  }

  const sphereOff = new THREE.MeshLambertMaterial({ color: 0x59626c });
  const sphereOn = new THREE.MeshLambertMaterial({ color: 0x1fd65f, emissive: 0x0d8a36 });
  const shellOff = new THREE.MeshLambertMaterial({ color: 0xaab4bf, transparent: true,
    opacity: 0.18, depthWrite: false });
  const shellOn = new THREE.MeshLambertMaterial({ color: 0xe5332a, emissive: 0x7a110c,
    transparent: true, opacity: 0.55, depthWrite: false });
  const boneMaterial = new THREE.MeshLambertMaterial({ color: 0x3b434c });
  const unitY = new THREE.Vector3(0, 1, 0);

  // The robot of one episode: one group per simulated body, its shapes in the body frame.
  function buildRobot(model) {
    const bodies = model.bodies.map(function () { return new THREE.Group(); });
    model.boxes.forEach(function (b) {
      const mesh = new THREE.Mesh(new THREE.BoxBufferGeometry(b.size[0], b.size[1], b.size[2]),
        new THREE.MeshLambertMaterial({ color: sideColor(b.link) }));
      mesh.position.fromArray(b.center);
      mesh.quaternion.set(b.quaternion[1], b.quaternion[2], b.quaternion[3], b.quaternion[0]);
      bodies[b.body].add(mesh);
    });
    model.segments.forEach(function (s) {
      const from = new THREE.Vector3().fromArray(s.from);
      const dir = new THREE.Vector3().fromArray(s.to).sub(from);
      const length = dir.length();
      if (length < 1e-4) return;
      const mesh = new THREE.Mesh(new THREE.CylinderBufferGeometry(0.007, 0.007, length, 8),
        boneMaterial);
      mesh.position.copy(from).addScaledVector(dir, 0.5);
      mesh.quaternion.setFromUnitVectors(unitY, dir.normalize());
      bodies[s.body].add(mesh);
    });
    const spheres = model.spheres.map(function (s) {
      const sole = s.foot >= 0;
      // Sole spheres are 5 mm: drawn larger so a lit one is visible from a few metres.
      const r = sole ? Math.max(s.radius, 0.011) : s.radius;
      const mesh = new THREE.Mesh(new THREE.SphereBufferGeometry(r, sole ? 10 : 18, sole ? 8 : 12),
        sole ? sphereOff : shellOff);
      mesh.position.fromArray(s.center);
      mesh.userData = { off: mesh.material, on: sole ? sphereOn : shellOn };
      bodies[s.body].add(mesh);
      return mesh;
    });
    const root = new THREE.Group();
    bodies.forEach(function (b) { root.add(b); });
    return { root: root, bodies: bodies, spheres: spheres };
  }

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

  episodes.forEach(function (ep, i) {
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
    const strip = terrainStrip(ep.meta.terrain, Math.floor(xmin - 1), Math.ceil(xmax + 1.5),
      laneSpacing - 0.05);
    strip.position.y = y0;
    ep.lane.add(strip);
    ep.robot = buildRobot(ep.model);
    ep.lane.add(ep.robot.root);
    const trail = new Float32Array(ep.frames * 3);
    for (let f = 0; f < ep.frames; ++f) trail.set(ep.torso(f), f * 3);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(trail, 3));
    ep.trail = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: ep.color }));
    ep.lane.add(ep.trail);
    scene.add(ep.lane);
  });

  // --- state -------------------------------------------------------------------------------

  const ui = {
    play: document.getElementById('play'), speed: document.getElementById('speed'),
    layout: document.getElementById('layout'), follow: document.getElementById('follow'),
    scrubber: document.getElementById('scrubber'), clock: document.getElementById('clock'),
    rows: document.querySelector('#episodes tbody'),
  };
  const state = { time: 0, playing: false, followed: 0, current: 0, rendered: 0 };
  const position = new THREE.Vector3(), positionB = new THREE.Vector3();
  const rotation = new THREE.Quaternion(), rotationB = new THREE.Quaternion();

  function sequence() { return ui.layout.value === 'sequence'; }
  function span() {
    if (sequence()) return episodes[state.current].duration;
    return Math.max.apply(null, episodes.map(function (e) { return e.duration; }));
  }

  // Every body of an episode at time t (s), between the two nearest recorded ticks.
  function pose(ep, t) {
    const at = Math.min(Math.max(t, 0), ep.duration) / ep.tick;
    const f0 = Math.min(Math.floor(at), ep.frames - 1);
    const f1 = Math.min(f0 + 1, ep.frames - 1);
    const a = at - f0;
    const width = ep.bodies * 7;
    ep.robot.bodies.forEach(function (group, b) {
      const p = ep.poses, o0 = f0 * width + b * 7, o1 = f1 * width + b * 7;
      position.set(p[o0], p[o0 + 1], p[o0 + 2]);
      positionB.set(p[o1], p[o1 + 1], p[o1 + 2]);
      rotation.set(p[o0 + 4], p[o0 + 5], p[o0 + 6], p[o0 + 3]);
      rotationB.set(p[o1 + 4], p[o1 + 5], p[o1 + 6], p[o1 + 3]);
      group.position.copy(position.lerp(positionB, a));
      group.quaternion.copy(rotation.slerp(rotationB, a));
    });
    const frame = Math.round(at);
    const s = ep.model.spheres.length;
    ep.robot.spheres.forEach(function (mesh, i) {
      mesh.material = ep.contacts[frame * s + i] ? mesh.userData.on : mesh.userData.off;
    });
    ep.trail.geometry.setDrawRange(0, frame + 1);
    ep.frame = frame;
  }

  function fixed(v, digits) { return (v >= 0 ? '\u2007' : '') + v.toFixed(digits); }

  const rows = episodes.map(function (ep, i) {
    const tr = document.createElement('tr');
    tr.innerHTML = '<td><span style="color:#' + ep.color.toString(16).padStart(6, '0') +
      '">\u25a0</span> </td><td></td><td></td><td></td><td></td><td></td><td></td>';
    tr.cells[0].appendChild(document.createTextNode(ep.meta.label));
    tr.title = ep.meta.individual + ', seed ' + ep.meta.seed + ', ' + ep.meta.terrain.type;
    tr.addEventListener('click', function () {
      state.followed = i;
      if (sequence()) { state.current = i; state.time = 0; }
      layout();
    });
    ui.rows.appendChild(tr);
    return tr;
  });

  // The panel's numbers at the episode's current frame: the paper's equation 5 so far.
  function updateRow(ep, i) {
    const cells = rows[i].cells;
    const start = ep.torso(0), now = ep.torso(ep.frame);
    const t = ep.frame * ep.tick;
    const dx = now[0] - start[0], dy = now[1] - start[1];
    const score = 1 + 15 * ep.frame / 600 + 10 * Math.hypot(dx, dy) + 20 * Math.max(dx, 0);
    const ended = ep.frame >= ep.frames - 1;
    const run = ep.meta.run;
    cells[1].textContent = t.toFixed(2);
    cells[2].textContent = fixed(dx, 3);
    cells[3].textContent = fixed(dy, 3);
    cells[4].textContent = fixed(t > 0 ? dx / t : 0, 3);
    cells[5].textContent = (ended ? run.score : score).toFixed(1);
    cells[6].textContent = ended ? run.end_reason.replace('_', ' ') : '';
    cells[6].className = ended ? 'ended' + (run.fell ? ' fell' : '') : '';
    rows[i].className = i === state.followed ? 'followed' : '';
    rows[i].style.opacity = sequence() && i !== state.current ? 0.45 : 1;
  }

  function layout() {
    episodes.forEach(function (ep, i) {
      ep.lane.position.y = sequence() ? 0 : i * laneSpacing;
      ep.lane.visible = !sequence() || i === state.current;
    });
    if (sequence()) state.followed = state.current;
    ui.scrubber.max = span().toFixed(3);
    ui.scrubber.step = episodes[state.followed].tick;
    placeCamera();
  }

  function followedTorso() {
    const ep = episodes[state.followed];
    return ep.robot.bodies[0].getWorldPosition(new THREE.Vector3());
  }

  function placeCamera() {
    update();
    const target = followedTorso();
    camera.position.set(target.x + 0.8, target.y - 2.2, target.z + 0.6);
    controls.target.copy(target);
    controls.update();
  }

  function update() {
    state.time = Math.min(Math.max(state.time, 0), span());
    episodes.forEach(function (ep, i) {
      if (!sequence() || i === state.current) {
        pose(ep, state.time);
      } else {
        ep.frame = i < state.current ? ep.frames - 1 : 0;  // played already, or still to come
      }
      updateRow(ep, i);
    });
    ui.scrubber.value = state.time;
    ui.clock.textContent = state.time.toFixed(2) + ' / ' + span().toFixed(2) + ' s';
    const ep = episodes[state.followed];
    const torso = ep.torso(ep.frame);
    status.dataset.time = (ep.frame * ep.tick).toFixed(3);
    status.dataset.torso = torso.map(function (v) { return v.toFixed(4); }).join(',');
  }

  // --- controls ----------------------------------------------------------------------------

  function setPlaying(on) {
    state.playing = on;
    ui.play.textContent = on ? 'Pause' : 'Play';
  }
  ui.play.addEventListener('click', function () {
    if (!state.playing && state.time >= span()) state.time = 0;
    setPlaying(!state.playing);
  });
  ui.scrubber.addEventListener('input', function () {
    setPlaying(false);
    state.time = parseFloat(ui.scrubber.value);
    update();
  });
  document.getElementById('title').addEventListener('click', function () {
    document.getElementById('panel').classList.toggle('collapsed');
  });
  ui.layout.addEventListener('change', function () {
    state.current = state.followed;
    layout();
  });
  window.addEventListener('keydown', function (e) {
    if (e.key === ' ' && e.target === document.body) {
      e.preventDefault();
      ui.play.click();
    }
  });
  window.addEventListener('resize', function () {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  // Frames are drawn while playing or after a change (scrubber, orbit, resize), not when idle.
  let dirty = true;
  controls.addEventListener('change', function () { dirty = true; });
  ['input', 'change', 'click'].forEach(function (type) {
    document.addEventListener(type, function () { dirty = true; }, true);
  });
  window.addEventListener('resize', function () { dirty = true; });
  let clock = performance.now();
  function frame(now) {
    const dt = Math.min((now - clock) / 1000, 0.1);
    clock = now;
    requestAnimationFrame(frame);
    if (!state.playing && !dirty) return;
    dirty = false;
    if (state.playing) {
      state.time += dt * parseFloat(ui.speed.value);
      if (state.time >= span()) {
        if (sequence() && state.current + 1 < episodes.length) {
          state.current += 1;
          state.time = 0;
          layout();
        } else {
          state.time = span();
          setPlaying(false);
        }
      }
    }
    update();
    if (ui.follow.checked) {
      // Move the orbit with the robot: the view's angle and distance stay the user's.
      const target = followedTorso();
      const delta = target.clone().sub(controls.target);
      camera.position.add(delta);
      controls.target.copy(target);
    }
    controls.update();
    renderer.render(scene, camera);
    state.rendered += 1;
    status.dataset.rendered = state.rendered;
  }

  // The address may pick the start: view.html#t=6&follow=2&layout=sequence&play
  function applyHash() {
    const params = new URLSearchParams(window.location.hash.slice(1));
    if (params.get('layout') === 'sequence') ui.layout.value = 'sequence';
    const follow = parseInt(params.get('follow'), 10);
    if (follow >= 1 && follow <= episodes.length) state.followed = state.current = follow - 1;
    layout();
    const t = parseFloat(params.get('t'));
    if (isFinite(t)) state.time = t;
    if (params.has('play')) setPlaying(true);
  }

  const totalFrames = episodes.reduce(function (n, e) { return n + e.frames; }, 0);
  applyHash();
  status.dataset.episodes = episodes.length;
  status.dataset.bodies = episodes.reduce(function (n, e) { return n + e.bodies; }, 0);
  status.dataset.frames = totalFrames;
  status.dataset.errors = window.walkoptErrors.length;
  if (status.dataset.state !== 'error') {
    status.dataset.state = 'ready';
    status.textContent = episodes.length + ' episode(s), ' + episodes[0].bodies + ' bodies, ' +
      totalFrames + ' frames';
  }
  requestAnimationFrame(frame);
})();
