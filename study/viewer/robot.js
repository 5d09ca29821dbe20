// The walkopt episode viewer, 3 of 6: the robot of one episode, drawn from its model and
// posed at any time of its recording.
(function (view) {
  'use strict';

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

  // One group per simulated body, its shapes in the body frame.
  view.buildRobot = function (model) {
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
  };

  const position = new THREE.Vector3(), positionB = new THREE.Vector3();
  const rotation = new THREE.Quaternion(), rotationB = new THREE.Quaternion();

  // Every body of an episode at time t (s), between the two nearest recorded ticks.
  view.pose = function (ep, t) {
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
  };
})(window.walkoptView = window.walkoptView || {});
