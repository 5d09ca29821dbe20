// The walkopt episode viewer, 1 of 6: the recording `study view` inlined into the page,
// decoded. The files run in order in one script (study/viewer/embed.cmake); each adds its
// part to window.walkoptView.
(function (view) {
  'use strict';

  // Poses are per-channel differences of integers in 1 / pose_scale units (study/viewer/view_json.cc).
  view.decodeEpisode = function (data, e) {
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
  };
})(window.walkoptView = window.walkoptView || {});
