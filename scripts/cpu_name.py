#!/usr/bin/env python3
"""The name results files give this machine's CPU: /proc/cpuinfo's model name, with the family and
model numbers added where a hypervisor hid the part number ("AMD EPYC" is a Zen 1 and a Zen 3
alike, machines 2x apart). Prints it; the studies' scripts import `cpu_name()`."""
import re
import sys


def cpu_name(info=None):
    info = info if info is not None else open("/proc/cpuinfo").read()
    model = re.search(r"^model name\s*:\s*(.+)$", info, re.M).group(1).strip()
    if not re.search(r"\d", model):
        family, number = (re.search(rf"^{k}\s*:\s*(\d+)$", info, re.M).group(1) for k in ("cpu family", "model"))
        model += f" family {family} model {number}"
    return model


if __name__ == "__main__":
    if sys.argv[1:] in (["-h"], ["--help"]):
        print(__doc__.strip())
    elif sys.argv[1:]:
        sys.exit("cpu_name: takes no arguments (--help says what it prints)")
    else:
        print(cpu_name())
