// Checks blc bench's index.html as a browser lays it out; tests/cli/report_browser.cmake loads it
// into a copy of the page (the report itself carries no script). Every image must have loaded
// and be drawn at a whole multiple of its size, every figure must lie within its row and beside
// the row's others, and the summary must be there with a row per scene linked to its section.
// The verdict goes into <pre id="verdict">: "PASS ..." or "FAIL" and a problem per line.
window.addEventListener("load", () => {
  const problems = [];
  const images = Array.from(document.images);
  for (const img of images) {
    const src = img.getAttribute("src");
    if (!img.complete || img.naturalWidth === 0) {
      problems.push("image not loaded: " + src);
      continue;
    }
    const zoom = img.clientWidth / img.naturalWidth;
    if (!Number.isInteger(zoom) || zoom < 1 || img.clientHeight !== zoom * img.naturalHeight)
      problems.push("image " + src + " drawn at " + img.clientWidth + "x" + img.clientHeight +
                    ", not a whole multiple of " + img.naturalWidth + "x" + img.naturalHeight);
  }
  // Half a pixel of slack for subpixel layout.
  const inside = (a, b) => a.left >= b.left - 0.5 && a.right <= b.right + 0.5 &&
                           a.top >= b.top - 0.5 && a.bottom <= b.bottom + 0.5;
  const rows = Array.from(document.querySelectorAll(".row"));
  for (const row of rows) {
    const r = row.getBoundingClientRect();
    const cells = Array.from(row.children);
    const top = cells.length ? cells[0].getBoundingClientRect().top : 0;
    for (const cell of cells) {
      const c = cell.getBoundingClientRect();
      const what = cell.querySelector("img") ? cell.querySelector("img").getAttribute("src")
                                             : cell.textContent;
      if (!inside(c, r)) problems.push("figure overflows its row: " + what);
      if (Math.abs(c.top - top) > 0.5) problems.push("figure wrapped below its row's first: " + what);
      for (const child of cell.querySelectorAll("img, figcaption"))
        if (!inside(child.getBoundingClientRect(), c))
          problems.push("figure's " + child.tagName.toLowerCase() + " overflows it: " + what);
    }
  }
  const scenes = document.querySelectorAll("section.scene");
  const summary = document.getElementById("summary");
  if (!summary || !/Which set to use/.test(summary.textContent))
    problems.push("no summary saying which set to use");
  else {
    if (summary.querySelectorAll("#verdicts tr").length < 2) problems.push("summary has no verdicts");
    if (summary.querySelectorAll("#winners tr").length !== scenes.length + 1)
      problems.push("summary's winners do not have a row per scene");
  }
  if (scenes.length === 0) problems.push("no scene");
  for (const link of document.querySelectorAll("a[href^='#']"))
    if (!document.getElementById(link.getAttribute("href").slice(1)))
      problems.push("link to nowhere: " + link.getAttribute("href"));
  for (const scene of scenes)
    if (!scene.querySelector("figure.plot svg title"))
      problems.push("no plot in " + scene.id);
  const verdict = document.createElement("pre");
  verdict.id = "verdict";
  verdict.textContent = problems.length
      ? "FAIL\n" + problems.join("\n")
      : "PASS " + images.length + " images, " + rows.length + " rows, " + scenes.length + " scenes";
  document.body.appendChild(verdict);
});
