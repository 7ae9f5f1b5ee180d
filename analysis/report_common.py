"""What the report's table modules share: the input error, the planner kinds, the statistics
and the markdown formatting, so every table formats a number the same way."""

import math


class InputError(Exception):
    """Bad input; the message is the one line printed before exiting with code 3."""


def is_idan(planner):
    return planner.startswith("idan")


def mean_sd(values):
    """Mean and sample standard deviation (n-1); sd is None for fewer than two values."""
    if not values:
        return None, None
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, None
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


def fmt_num(v):
    return "—" if v is None else f"{v:.3g}"


def fmt_mean_sd(stat):
    m, sd = stat
    if m is None:
        return "—"
    return fmt_num(m) if sd is None else f"{fmt_num(m)} ± {fmt_num(sd)}"


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)
