#!/usr/bin/env python3
"""One seeded mutation of a valid input, for tests/cases/fuzz.sh.

  fuzzMutations.py dictionary SEED < magDEMProperties > mutated
  fuzzMutations.py particles SEED < particles.dat > mutated

dictionary: a value of a random 'key value;' entry replaced by one of
VALUES (described as "line N: key -> 'value'"), or a random '}' or ';'
deleted; particles: a random field of a row
replaced by one of VALUES, or a row truncated. The mutation is described
on stderr.
"""
import random
import re
import sys

VALUES = ["0", "-1", "1e300", "-1e-300", "nan", "inf", "-inf", "abc", "", "(1 2)", "yes",
          "1e", "2147483648", "0x10", "1e-320"]
ENTRY = re.compile(r"^(\s*[A-Za-z]\w*\s+)([^;{}()\n]+|\([^\n;]*\))(;.*)$")


def mutate_dictionary(lines, rng):
    entries = [k for k, line in enumerate(lines) if ENTRY.match(line)
               and not line.lstrip().startswith(("version", "format", "class", "object"))]
    if rng.random() < 0.8:
        k = rng.choice(entries)
        value = rng.choice(VALUES)
        match = ENTRY.match(lines[k])
        lines[k] = f"{match.group(1)}{value}{match.group(3)}"
        return f"line {k + 1}: {match.group(1).split()[0]} -> '{value}'"
    marks = [(k, c) for k, line in enumerate(lines) for c in "};" if c in line
             and not line.lstrip().startswith("//")]
    k, c = rng.choice(marks)
    lines[k] = lines[k].replace(c, "", 1)
    return f"line {k + 1}: '{c}' deleted"


def mutate_particles(lines, rng):
    k = rng.choice([k for k, line in enumerate(lines) if line.split()])
    fields = lines[k].split()
    if rng.random() < 0.8:
        field = rng.randrange(len(fields))
        fields[field] = rng.choice(VALUES)
        lines[k] = " ".join(fields)
        return f"row {k + 1}, field {field + 1} -> '{fields[field]}'"
    lines[k] = " ".join(fields[:rng.randrange(len(fields))])
    return f"row {k + 1} truncated"


def main():
    kind, seed = sys.argv[1], int(sys.argv[2])
    rng = random.Random(f"{kind}-{seed}")
    lines = sys.stdin.read().split("\n")
    what = (mutate_dictionary if kind == "dictionary" else mutate_particles)(lines, rng)
    sys.stdout.write("\n".join(lines))
    sys.stderr.write(f"mutation {kind} {seed}: {what}\n")


if __name__ == "__main__":
    main()
