#!/usr/bin/env bash
# The layering rule (docs/architecture.md): pipeline -> io, planners -> core; io never sees
# planners; core sees only itself; synthetic (the generator) sees core and io. Fails naming
# every include that breaks it.
set -u
cd "$(dirname "$0")/../.."
status=0
check() {  # folder, allowed top-level folders of its project includes
  local folder=$1; shift
  local allowed=" $* "
  while IFS= read -r hit; do
    local file=${hit%%:*} rest=${hit#*:}
    rest=${rest#*:}
    local inc=${rest#*\"}
    inc=${inc%%\"*}
    local top=${inc%%/*}
    if [[ "$inc" == */* && "$allowed" != *" $top "* ]]; then
      echo "layering: $file includes \"$inc\" ($folder/ may include only:$allowed)"
      status=1
    fi
  done < <(grep -rn '^#include "' "$folder" --include='*.hpp' --include='*.cpp')
}
check core core
check planners core planners
check io core io tideplan
check synthetic core io synthetic tideplan
exit $status
