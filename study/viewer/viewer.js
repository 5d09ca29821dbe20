// The walkopt episode viewer, 6 of 6: playback. Decodes the recording `study view` inlined
// into the page and replays it with three.js (r111, Debian's libjs-three): the clock, the
// layout, the camera and the controls. Ground frame: x forward, y left, z up.
(function (view) {
  'use strict';

  const status = document.getElementById('status');
  const data = JSON.parse(document.getElementById('walkopt-data').textContent);
  THREE.Object3D.DefaultUp.set(0, 0, 1);
  const episodes = data.episodes.map(function (e) { return view.decodeEpisode(data, e); });
  const world = view.buildScene(episodes);
  const camera = world.camera, controls = world.controls, renderer = world.renderer;

  // --- state -------------------------------------------------------------------------------

  const ui = {
    play: document.getElementById('play'), speed: document.getElementById('speed'),
    layout: document.getElementById('layout'), follow: document.getElementById('follow'),
    scrubber: document.getElementById('scrubber'), clock: document.getElementById('clock'),
    rows: document.querySelector('#episodes tbody'),
  };
  const state = { time: 0, playing: false, followed: 0, current: 0, rendered: 0 };

  function sequence() { return ui.layout.value === 'sequence'; }
  function span() {
    if (sequence()) return episodes[state.current].duration;
    return Math.max.apply(null, episodes.map(function (e) { return e.duration; }));
  }

  const updateRow = view.episodeTable(episodes, ui.rows, function (i) {
    state.followed = i;
    if (sequence()) { state.current = i; state.time = 0; }
    layout();
  });

  function layout() {
    episodes.forEach(function (ep, i) {
      ep.lane.position.y = sequence() ? 0 : i * world.laneSpacing;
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
        view.pose(ep, state.time);
      } else {
        ep.frame = i < state.current ? ep.frames - 1 : 0;  // played already, or still to come
      }
      updateRow(ep, i, i === state.followed, sequence() && i !== state.current);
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
    renderer.render(world.scene, camera);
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
})(window.walkoptView);
