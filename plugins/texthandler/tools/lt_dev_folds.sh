#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Lithuanian development folds (docs/text-prediction.md, "Lithuanian development folds"):
# fold k (0-3) tests the lines NR%4==k of config/corpora/lt/medical.txt against a topic
# model and a word-form lexicon made from the other three quarters plus the other training
# files (lt/daily.txt, lt/patient.txt) only, so no tested word is in the lexicon because it
# was tested. Never the held-out files.
# Usage: lt_dev_folds.sh WORKDIR [quadrobot-predict-eval options, e.g. --weights "..."]
# LEXICON_OPTS="..." passes options to make_lexicon.py (a fresh WORKDIR for each variant; the
# default is the shipped lexicon's options, $shipped_lexicon below).
# LT_TRAINING="daily.txt" names the other training files of config/corpora/lt/ (default: all
# of them, as shipped; "daily.txt" alone is the corpus before session 10).
# Prints each fold's line and the TPOC over all four folds' words.
set -euo pipefail
src=$(cd "$(dirname "$0")/../../.." && pwd)
bin=${QUADROBOT_BIN:-$src/build/dev/bin}
# The options the shipped lt/lexicon.lm is made with (plugins/texthandler/tools/CMakeLists.txt).
shipped_lexicon="--background $src/config/corpora/lt/ud-alksnis.txt --background $src/config/corpora/lt/ud-hse.txt"
read -r -a lexicon_opts <<< "${LEXICON_OPTS-$shipped_lexicon}"
training=()
for f in ${LT_TRAINING-daily.txt patient.txt}; do
    training+=(--corpus "$src/config/corpora/lt/$f")
done
work=$1
shift
mkdir -p "$work"
for k in 0 1 2 3; do
    d=$work/f$k
    if [ ! -f "$d/config/models/lt/lexicon.lm" ]; then
        rm -rf "$d"
        mkdir -p "$d"
        cp -r "$src/config" "$d/config"
        rm "$d/config/models/lt/lexicon.lm"  # made below; its presence marks a finished fold
        awk -v k=$k 'NR%4==k' "$src/config/corpora/lt/medical.txt" > "$d/dev.txt"
        awk -v k=$k 'NR%4!=k' "$src/config/corpora/lt/medical.txt" > "$d/train.txt"
        "$bin/quadrobot-train-model" --corpus "$d/train.txt" "${training[@]}" --cardinality 3 \
            --out "$d/config/models/lt/medical.db" > /dev/null
        python3 "$src/plugins/texthandler/tools/make_lexicon.py" --corpus "$d/train.txt" \
            "${training[@]}" "${lexicon_opts[@]}" \
            --out "$d/lexicon.tmp" && mv "$d/lexicon.tmp" "$d/config/models/lt/lexicon.lm" &
        if [ $((k % 2)) = 1 ]; then wait; fi
    fi
done
wait
for k in 0 1 2 3; do
    d=$work/f$k
    "$bin/quadrobot-predict-eval" --config "$d/config/quadrobot.xml" --language lt --folds 0 \
        --dev "medical=$d/dev.txt" --dump "$d/dump.tsv" "$@" 2> /dev/null | grep -E '^(dev|EM)' &
done
wait
cat "$work"/f?/dump.tsv | awk -F'\t' '$1 != "word" { n += $2; t += $3; w++ }
    END { printf "4 folds: words=%d TPOC=%.2f%%\n", w, 100 * t / n }'
