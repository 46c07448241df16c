"""scripts/cpu_name.py: how results files name a CPU. A model name a hypervisor stripped of its
part number gets the family and model numbers, so two machines 2x apart keep two names."""
import os
import sys

from conftest import SOURCE

sys.path.insert(0, os.path.join(SOURCE, "scripts"))
from cpu_name import cpu_name  # noqa: E402 (the path just above)


def cpuinfo(name, family, model):
    return f"processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: {family}\nmodel\t\t: {model}\n" \
           f"model name\t: {name}\nstepping\t: 2\n"


def test_a_hidden_part_number_gets_family_and_model():
    assert cpu_name(cpuinfo("AMD EPYC", 23, 1)) == "AMD EPYC family 23 model 1"
    assert cpu_name(cpuinfo("AMD EPYC", 25, 1)) == "AMD EPYC family 25 model 1"


def test_a_name_with_its_part_number_stays_as_it_is():
    name = "Intel(R) Xeon(R) Platinum 8488C"
    assert cpu_name(cpuinfo(name, 6, 143)) == name
