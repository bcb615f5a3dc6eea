#!/usr/bin/env bash
# Refreshes the vendored Plotly (static/vendor/) from the npm registry:
#   scripts/refresh-plotly.sh [VERSION]    (default: the version in static/vendor/plotly-version.txt)
# Two of Plotly's partial bundles, each a whole Plotly holding only some trace types:
#   plotly-basic.min.js  scatter, bar, pie: every 2-D figure, loaded with the page;
#   plotly-gl3d.min.js   scatter3d, mesh3d, ...: the handling surface only, loaded the
#                        first time that figure is drawn (static/js/figures/plotly.js).
# Writes both, Plotly's licence, the version, and the version in the URLs the page
# asks for (index.html, figures/plotly.js): versioned URLs are cached for a year.
# The server compresses them (brotli at compile time, gzip at start): no .gz here.
set -euo pipefail
cd "$(dirname "$0")/.."
vendor=static/vendor
version=${1:-$(cat "$vendor/plotly-version.txt" 2>/dev/null || echo latest)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$vendor"
for bundle in basic gl3d; do
  tarball=$(npm pack --silent --pack-destination "$work" "plotly.js-$bundle-dist-min@$version")
  mkdir -p "$work/$bundle"
  tar -xzf "$work/$tarball" -C "$work/$bundle"
  cp "$work/$bundle/package/plotly-$bundle.min.js" "$vendor/plotly-$bundle.min.js"
  node -p "require('$work/$bundle/package/package.json').version" > "$work/$bundle.version"
done
if ! cmp -s "$work/basic.version" "$work/gl3d.version"; then
  echo "the bundles' versions differ: $(cat "$work/basic.version") and $(cat "$work/gl3d.version")" >&2
  exit 1
fi
cp "$work/basic/package/LICENSE" "$vendor/plotly-LICENSE.txt"
cp "$work/basic.version" "$vendor/plotly-version.txt"
v=$(cat "$vendor/plotly-version.txt")
sed -i "s|\(plotly-[a-z0-9]*\.min\.js\)?v=[0-9A-Za-z.-]*|\1?v=$v|g" static/index.html static/js/figures/plotly.js
for bundle in basic gl3d; do
  echo "plotly.js-$bundle-dist-min $v: $(wc -c < "$vendor/plotly-$bundle.min.js") bytes"
done
