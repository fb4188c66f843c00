#!/usr/bin/env bash
# Regenerates docs/figures/: the paper's Figures 3, 4, 6, 7 and a Figure 8-like
# gallery over the shipped models, the tonal value maps and the presets (and ../shared/data's research models when that
# folder exists), in both styles. SVGs beside PNGs (rasterized with rsvg-convert).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" hatch
hatch="${BUILD_DIR:-$root/build}/hatch"
fig="$root/docs/figures"
shared="$root/../shared/data"
mkdir -p "$fig"

# render NAME MODEL [options...]: NAME.svg + NAME.png in docs/figures
render() {
  local name="$1" model="$2"
  shift 2
  "$hatch" "$model" -o "$fig/$name.svg" "$@"
  rsvg-convert -b white -o "$fig/$name.png" "$fig/$name.svg"
  echo "figures: $fig/$name.png"
}

pick() {  # the first model that exists
  for m in "$@"; do [ -f "$m" ] && { echo "$m"; return; }; done
}

# Figure 3: velocity field, cross field, final result (the paper uses Venus)
m3="$(pick "$shared/venus.obj" "$root/data/spot.obj")"
v3="--view 0,0"
[ "$(basename "$m3")" = spot.obj ] && v3="--view 60,15"
render fig3a-velocity "$m3" $v3 --style paper --layers hatch --theta1 1 --theta2 0.001 --silhouette-band 0.0005
render fig3b-cross "$m3" $v3 --style paper --layers cross --theta1 1 --theta2 0.999 --silhouette-band 0.0005
render fig3c-result "$m3" $v3

# Figure 4: cross field from the SPH normal (eq. 7) vs the triangle normal, on a sphere
render fig4a-sph-normal "$root/data/sphere.obj" --view 0,0 --style paper --layers cross --normals sph \
  --theta1 1 --theta2 0.999 --silhouette-band 0.0005
render fig4b-triangle-normal "$root/data/sphere.obj" --view 0,0 --style paper --layers cross --normals triangle \
  --theta1 1 --theta2 0.999 --silhouette-band 0.0005

# Figure 6: the four levels, added one at a time
render fig6a-highlights "$root/data/sphere.obj" --view 0,0 --light -1,-1,-2 --layers outline
render fig6b-midtones "$root/data/sphere.obj" --view 0,0 --light -1,-1,-2 --layers outline,hatch
render fig6c-shadows "$root/data/sphere.obj" --view 0,0 --light -1,-1,-2 --layers outline,hatch,cross
render fig6d-silhouettes "$root/data/sphere.obj" --view 0,0 --light -1,-1,-2

# Cast shadows: the sphere over a plane (scripts/shadow_scene.py) lit from above, without and with --shadows
scene="$(mktemp -d)/sphere-over-plane.obj"
python3 "$root/scripts/shadow_scene.py" "$scene"
render shadows-before "$scene" --up z --view 15,35 --light 0.6,-0.5,-1
render shadows-after "$scene" --up z --view 15,35 --light 0.6,-0.5,-1 --shadows

# Figure 7: evolution of the bitorus with the solver steps
"$hatch" "$root/data/bitorus.off" -o "$fig/fig7-bitorus.svg" --steps 40 --frames 10 --style paper
for f in "$fig"/fig7-bitorus*.svg; do rsvg-convert -b white -o "${f%.svg}.png" "$f"; echo "figures: ${f%.svg}.png"; done

# Figure 8: gallery, both styles
for m in "$root"/data/*.obj "$root"/data/*.off "$root"/data/*.ply \
         "$shared"/{bunny,fertility,kitten,maxplanck,fandisk,cow,elephant,dragon_nonmanifold}.*; do
  [ -f "$m" ] || continue
  n="$(basename "${m%.*}")"
  [ "$n" = sphere ] && continue
  [ "$n" = spot_quads ] && continue
  for style in lines paper; do
    render "gallery-$n-$style" "$m" --style "$style"
  done
done

# The tonal value maps (data/tone-maps) on spot, 360 px wide for the README
for t in paper smooth triple; do
  "$hatch" "$root/data/spot.obj" -o "$fig/tone-map-$t.svg" --tone-map "$t"
  rsvg-convert -b white -w 360 -o "$fig/tone-map-$t.png" "$fig/tone-map-$t.svg"
  echo "figures: $fig/tone-map-$t.png"
done

# The presets (data/presets) on spot, each page scaled to 400 px wide for the README
for p in figure8 plotter-a4 poster; do
  "$hatch" "$root/data/spot.obj" -o "$fig/preset-$p.svg" --config "$p"
  rsvg-convert -b white -w 400 -o "$fig/preset-$p.png" "$fig/preset-$p.svg"
  echo "figures: $fig/preset-$p.png"
done
