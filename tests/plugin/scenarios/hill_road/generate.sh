#!/usr/bin/env bash
# The integration tests' small scenario: a 2 km two-way road over a hill (A 0 m, B 50 m, C 0 m: ±5 %),
# traffic both ways. Regenerate with this script (needs netconvert); the outputs are committed.
set -euo pipefail
cd "$(dirname "$0")"
cat > hill.nod.xml <<'XML'
<nodes>
    <node id="A" x="0" y="0" z="0" type="priority"/>
    <node id="B" x="1000" y="0" z="50" type="priority"/>
    <node id="C" x="2000" y="0" z="0" type="priority"/>
</nodes>
XML
cat > hill.edg.xml <<'XML'
<edges>
    <edge id="AB" from="A" to="B" numLanes="1" speed="22.22"/>
    <edge id="BC" from="B" to="C" numLanes="1" speed="22.22"/>
    <edge id="CB" from="C" to="B" numLanes="1" speed="22.22"/>
    <edge id="BA" from="B" to="A" numLanes="1" speed="22.22"/>
</edges>
XML
netconvert -n hill.nod.xml -e hill.edg.xml --no-turnarounds true -o hill.net.xml --no-warnings true >/dev/null
rm hill.nod.xml hill.edg.xml
