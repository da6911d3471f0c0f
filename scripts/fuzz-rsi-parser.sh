#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Fuzzes the RSI telegram parsers with libFuzzer (clang), AddressSanitizer and UBSan for a bounded time.
#   scripts/fuzz-rsi-parser.sh [WORK_DIR] [SECONDS] [SEED]
# Exit status non-zero when a crash or a broken property is found (the input is left in WORK_DIR).
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
work="${1:-/tmp/p2pvs-rsi-fuzz}"
seconds="${2:-60}"
# 0 lets libFuzzer draw a seed; ctest passes a fixed one so that a CI lane is red only on a changed tree.
seed="${3:-0}"
cxx="${CXX:-clang++}"
mkdir -p "$work/corpus"
cp "$src"/test/rsi/fuzz_corpus/* "$work/corpus/"
"$cxx" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -I"$src/src/rsi/include" -I"$src/test/rsi" \
  "$src/test/rsi/fuzz_telegram_parser.cpp" "$src/src/rsi/XmlScanner.cpp" "$src/src/rsi/TelegramParser.cpp" \
  "$src/src/rsi/TelegramWriter.cpp" -o "$work/fuzz_telegram_parser"
cd "$work"
./fuzz_telegram_parser -seed="$seed" -max_total_time="$seconds" -max_len=4096 -print_final_stats=1 corpus
