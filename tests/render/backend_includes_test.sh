#!/usr/bin/env bash
# The layering of render/ and views/, from their #include lines:
#   backend_includes_test.sh SOURCE_DIR
# render/ (src/render, include/fleet/render) includes only fleet/core/ and fleet/render/
# headers: the drawing backend knows nothing of worlds, robots or runs; views/ and every other
# module include no GL, OSMesa, libpng or FreeType header (only src/render/ sees them).
set -euo pipefail
cd "$1"
status=0
upward=$(grep -rnE '#include "fleet/' src/render include/fleet/render |
         grep -vE '#include "fleet/(core|render)/' || true)
if [[ -n $upward ]]; then
  echo "render/ includes a module above core/:"; echo "$upward"; status=1
fi
graphics=$(grep -rnE '#include <(GL/|png\.h|pngconf\.h|ft2build\.h)|#include FT_' src include python |
           grep -v '^src/render/' || true)
if [[ -n $graphics ]]; then
  echo "GL/OSMesa/libpng/FreeType outside src/render/:"; echo "$graphics"; status=1
fi
exit $status
