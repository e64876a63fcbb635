// The primary sidebar (the book's title, the search field, the chapters) as one navigation
// landmark, so that screen readers find all of it; the theme leaves the title outside any landmark.
document.addEventListener("DOMContentLoaded", () => {
  const sidebar = document.getElementById("pst-primary-sidebar");
  if (sidebar && !sidebar.hasAttribute("role")) {
    sidebar.setAttribute("role", "navigation");
    sidebar.setAttribute("aria-label", "Book");
  }
});
