// booktie: following a mark's link to its check opens the check's fold (a <details> in the cell).
function booktieOpenCheck() {
  const id = decodeURIComponent(window.location.hash.slice(1));
  if (!id.startsWith("check-")) return;
  const cell = document.getElementById(id);
  const fold = cell && cell.querySelector("details");
  if (fold) {
    fold.open = true;
    cell.scrollIntoView();
  }
}
window.addEventListener("hashchange", booktieOpenCheck);
document.addEventListener("DOMContentLoaded", booktieOpenCheck);
