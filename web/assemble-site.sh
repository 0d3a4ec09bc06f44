#!/usr/bin/env bash
# The static site's pages (the module's API: docs/web-api.md): the chooser, the panel's
# scripts and style, one <id>.html per chapter (copies of chapter.html: a page knows its chapter by its
# own name), and KaTeX's css/js/fonts from web/node_modules (pinned by web/package-lock.json; no CDN).
# The build (cmake/WebSite.cmake) adds mathsynth.js/.wasm and mathsynth-api.js to the same folder.
#   web/assemble-site.sh SITE_DIR
set -euo pipefail
web="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$web")"
site="${1:?usage: web/assemble-site.sh SITE_DIR}"

# KaTeX from the lockfile: npm's cache makes a second install offline; the first needs the registry.
if [ ! -f "$web/node_modules/katex/dist/katex.mjs" ]; then
  command -v npm >/dev/null 2>&1 || { echo "assemble-site: npm is missing (apt-get install npm)" >&2; exit 1; }
  (cd "$web" && { npm ci --offline --no-audit --no-fund >/dev/null 2>&1 || npm ci --no-audit --no-fund >/dev/null; }) ||
    { echo "assemble-site: npm ci in $web failed (the first install needs the npm registry)" >&2; exit 1; }
fi

# A page as the site serves it: each of its "<!-- part NAME ..." lines replaced by web/site/parts/NAME,
# the pieces every page shares (its head, the language buttons), written once.
page() {
  awk -v parts="$web/site/parts" '
    /^<!-- part [a-z_.]+/ { f = $3; sub(/:$/, "", f); f = parts "/" f; n = 0; while ((getline line < f) > 0) { print line; n++ }; close(f)
                            if (n == 0) { print "assemble-site: " f " is missing or empty" > "/dev/stderr"; exit 1 }; next }
    { print }' "$1" > "$2.tmp" && mv -f "$2.tmp" "$2"
}

mkdir -p "$site/katex"
for f in "$web"/site/*; do
  name="$(basename "$f")"
  [ -d "$f" ] && continue  # parts/: put into the pages
  case "$name" in
    mathsynth-api.js|chapter.html) continue ;;  # copied by the build; the template below
    *.html) page "$f" "$site/$name" ;;
    *) cp -f "$f" "$site/$name.tmp" && mv -f "$site/$name.tmp" "$site/$name" ;;
  esac
done
# One page per chapter the module holds (SITE/chapters.json, written by cmake/WebSite.cmake from the
# module's list), none for a chapter left out of it: the chooser lists the same ones. A page an
# older build left for a chapter of the suite that is not in the module now is removed.
[ -f "$site/chapters.json" ] || { echo "assemble-site: $site/chapters.json is missing (the build writes it)" >&2; exit 1; }
chapters="$(tr -d '[]" \n' < "$site/chapters.json" | tr ',' ' ')"
for id in $chapters; do
  [[ $id =~ ^[a-z_0-9]+$ ]] || { echo "assemble-site: bad chapter id '$id' in $site/chapters.json" >&2; exit 1; }
  page "$web/site/chapter.html" "$site/$id.html"
done
grep -E '^add_demo\(' "$root/CMakeLists.txt" | sed -E 's/add_demo\(([a-z_0-9]+) .*/\1/' | while read -r id; do
  [[ " $chapters " == *" $id "* ]] || rm -f "$site/$id.html"
done
dist="$web/node_modules/katex/dist"
cp -f "$dist/katex.min.css" "$dist/katex.min.js" "$site/katex/"
rm -f "$site/katex/katex.mjs"  # an older site's copy (the pages load the minified build)
# woff2 only: every browser that has WebGL 2 reads it (katex.min.css lists woff and ttf after it).
rm -rf "$site/katex/fonts.tmp" && mkdir "$site/katex/fonts.tmp" && cp "$dist"/fonts/*.woff2 "$site/katex/fonts.tmp/" &&
  rm -rf "$site/katex/fonts" && mv "$site/katex/fonts.tmp" "$site/katex/fonts"
