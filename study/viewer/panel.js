// The walkopt episode viewer, 5 of 6: the table of episodes, one row each, with the numbers
// at the episode's current frame.
(function (view) {
  'use strict';

  function fixed(v, digits) { return (v >= 0 ? '\u2007' : '') + v.toFixed(digits); }

  // Rows in `tbody`; a click on row i calls onPick(i). Returns update(ep, i, followed, dimmed).
  view.episodeTable = function (episodes, tbody, onPick) {
    const rows = episodes.map(function (ep, i) {
      const tr = document.createElement('tr');
      tr.innerHTML = '<td><span style="color:#' + ep.color.toString(16).padStart(6, '0') +
        '">\u25a0</span> </td><td></td><td></td><td></td><td></td><td></td><td></td>';
      tr.cells[0].appendChild(document.createTextNode(ep.meta.label));
      tr.title = ep.meta.individual + ', seed ' + ep.meta.seed + ', ' + ep.meta.terrain.type;
      tr.addEventListener('click', function () { onPick(i); });
      tbody.appendChild(tr);
      return tr;
    });

    // The paper's equation 5 so far, until the episode ends; then its recorded score.
    return function update(ep, i, followed, dimmed) {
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
      rows[i].className = followed ? 'followed' : '';
      rows[i].style.opacity = dimmed ? 0.45 : 1;
    };
  };
})(window.walkoptView = window.walkoptView || {});
