"""The packaged binary loads on long-term Linux distributions: fmu-pack links it with zig against
glibc 2.17, so no symbol may need a newer glibc. A native link needs the build host's glibc
(2.35 on Ubuntu 22.04), which RHEL 8/9 and Ubuntu 20.04 do not have."""
import os
import platform
import re
import shutil
import subprocess

import pytest

BASELINE = (2, 17)


@pytest.mark.skipif(platform.system() != "Linux" or platform.machine() != "x86_64",
                    reason="the glibc baseline applies to the linux64 binary")
def test_packaged_binary_needs_at_most_glibc_2_17(unzipped, md):
    so = os.path.join(unzipped, "binaries", "linux64", md.coSimulation.modelIdentifier + ".so")
    assert os.path.exists(so), so
    objdump = shutil.which("objdump")
    assert objdump, "objdump (binutils) is needed to read the symbol versions"
    out = subprocess.run([objdump, "-T", so], capture_output=True, text=True, check=True).stdout
    versions = {tuple(int(x) for x in m.groups()) for m in re.finditer(r"GLIBC_(\d+)\.(\d+)", out)}
    assert versions, "no versioned glibc symbols found: not a dynamically linked glibc binary?"
    newest = max(versions)
    assert newest <= BASELINE, f"binary needs GLIBC_{newest[0]}.{newest[1]} > 2.17"
    # The FMI entry points are exported (a zig link must not drop them).
    for f in ("fmi2Instantiate", "fmi2DoStep", "fmi2GetFMUstate", "fmi2FreeFMUstate"):
        assert re.search(rf"\b{f}\b", out), f
