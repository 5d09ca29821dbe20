// The walkopt episode viewer, 2 of 6: the ground under one lane. Ground frame: x forward,
// y left, z up.
(function (view) {
  'use strict';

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
  view.terrainStrip = function (terrain, x0, x1, width) {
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
  };
})(window.walkoptView = window.walkoptView || {});
