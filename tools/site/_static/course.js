// The course website's one script (tools/build_site.py).
// Opened from disk (file://), the browser refuses the search page's fetch() of each result page
// for its summary; the results are listed by title and section without one.
if (window.location.protocol === "file:" && typeof DOCUMENTATION_OPTIONS !== "undefined") {
  DOCUMENTATION_OPTIONS.SHOW_SEARCH_SUMMARY = false;
}
