#pragma once
/// One check of every value option of every verb, added by main() after the verbs registered
/// theirs, so that no verb converts a value silently and no verb needs to remember to check:
///   - an integer option (CLI11's types UINT and INT) takes decimal digits only, with a '-' for
///     INT: `--seed -1` would otherwise wrap to 2^64 - 1 and run, and CLI11 reads 010 as 8;
///   - a real option (FLOAT) takes a finite number: `--duration nan` passes every range check
///     (each comparison is false) and then runs for ever;
///   - a value option refuses the empty string, which names no file, kind or shard, and a value
///     starting with "--", which is the next option taken as a value (`--set --out DIR`).
/// A refusal is a CLI11 validation error (exit 2) naming the option, the value and what it takes.

#include <CLI/CLI.hpp>

namespace seaforce::cli {

/// Adds the checks to every option of `app` and of its subcommands, recursively.
void check_every_option(CLI::App& app);

}  // namespace seaforce::cli
