#!/usr/bin/env bash
# Builds the Debian package (build/rocketsim_<version>_<arch>.deb) and checks
# it without a container: its Depends (from dpkg-shlibdeps) name the Qt and
# VTK libraries, its desktop entry and AppStream metainfo validate, and the
# rocketsim-cli unpacked into a scratch root flies the unpacked example from
# another directory. Usage: scripts/package.sh [build-dir]
# Then: sudo apt install ./build/rocketsim_*.deb
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"

"$here/scripts/setup.sh" "$build"
need=()
for p in appstream desktop-file-utils; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

rm -f "$build"/rocketsim_*.deb
(cd "$build" && cpack -G DEB >/dev/null)
deb="$(ls "$build"/rocketsim_*.deb)"
fail() { echo "package: $*" >&2; exit 1; }

depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
for lib in libqt6core6 libqt6widgets6 libqt6charts6 libvtk9; do
  grep -q "$lib" <<<"$depends" || fail "$deb does not depend on $lib"
done

root="$(mktemp -d)"
trap 'rm -rf "$root"' EXIT
dpkg-deb -x "$deb" "$root"
for f in usr/bin/rocketsim usr/bin/rocketsim-cli usr/share/rocketsim/examples/example.rsim \
  usr/share/mime/packages/rocketsim.xml usr/share/doc/rocketsim/README.md; do
  [ -e "$root/$f" ] || fail "$f missing from $deb"
done
ls "$root"/usr/share/applications/*.desktop "$root"/usr/share/icons/hicolor/scalable/apps/*.svg >/dev/null
ls "$root"/usr/share/rocketsim/motors/*.eng >/dev/null
desktop-file-validate "$root"/usr/share/applications/*.desktop
appstreamcli validate --no-net "$root"/usr/share/metainfo/*.metainfo.xml

mkdir "$root/elsewhere"
(cd "$root/elsewhere" && env -u ROCKETSIM_RESOURCES_DIR -u ROCKETSIM_MOTOR_DIR -u ROCKETSIM_RESOURCES \
  "$root/usr/bin/rocketsim-cli" run "$root/usr/share/rocketsim/examples/example.rsim" --runs 20 \
  --summary summary.json 2>/dev/null)
grep -q '"apogee_m"' "$root/elsewhere/summary.json" || fail "the unpacked rocketsim-cli did not fly the example"
echo "package: $deb ($(du -h "$deb" | cut -f1)), checked"
