#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Builds the Lithuanian word-form lexicon of the TextHandler (docs/text-prediction.md).

Lithuanian is highly inflected: "skauda", "skaudėjo", "skaudės" are one verb, "galva",
"galvą", "galvos" one noun. A stem list predicts badly, so the lexicon holds the inflected
forms of the words the training corpus uses, expanded with hunspell's own tools:

1. every word of the training corpora is stemmed with `hunspell -s` (Debian hunspell-lt's
   lt_LT dictionary): the dictionary entries it comes from;
2. those entries are expanded to all their forms with `unmunch` (Debian hunspell-tools) and
   the dictionary's affix file, leaving out the rarely typed particle prefixes be-, te-,
   tebe-, nebe- (so "nenoriu" stays, "tebenoriu" goes);
3. each form gets a prior probability from a character 4-gram model of the training words
   (interpolated Witten-Bell): forms that look like what patients write ("-u", "-ti",
   "-ą" endings, short forms) rank above participles nobody types;
4. every other dictionary entry (its base form: "nosis", "kodėl", "saulė") is added with
   its prior, so words the corpus never touches can be completed too, and so are the
   requests a patient makes of any verb: the polite imperative and the future of the second
   person plural ("atneškite", "pataisykite", "ar ateisite"), with every verbal prefix;
5. the most probable forms are written as an ARPA-style count file (the format of
   Onboard's word models, read by NgramModel::loadCounts), pseudo-counts = prior * 1e9;
   proper nouns keep their capital ("Vilnius");
6. what a patient does not write as a word is left out, since the lexicon's words are
   offered as predictions: hunspell-lt's acronyms ("API", "TODO", "ES"), names with an inner
   capital ("BeOS", "kB") and abbreviations, which Lithuanian writes without a vowel or as a
   single letter ("mln", "kg", "Nr", "K"), unless the training corpus uses the word.

Only training corpora go in: the held-out statements must not lend their words.
Usage: make_lexicon.py --corpus config/corpora/lt/medical.txt --out config/models/lt/lexicon.lm
"""
import argparse
import collections
import math
import os
import re
import subprocess
import sys
import tempfile

DIC = "/usr/share/hunspell/lt_LT.dic"
AFF = "/usr/share/hunspell/lt_LT.aff"
ENCODING = "iso-8859-13"  # the SET line of lt_LT.aff
# Particle prefixes left out (flag X: be-, te-, tebe-; nebe- of flags N and S).
DROP_PREFIX_FLAGS = {"X"}
KEEP_PREFIXES = {"N": {"ne"}, "S": {"ne", "nesi"}}
ORDER = 4
VOWELS = set("aąeęėiįyouųū")
# The one-letter words of Lithuanian ("o" but, "a" ah, "į" into); other single letters are
# initials and abbreviations.
ONE_LETTER_WORDS = {"a", "o", "į"}


def patient_word(word):
    """False for acronyms ("API"), inner capitals ("BeOS", "kB") and abbreviations ("mln")."""
    if any(c.isupper() for c in word[1:]):
        return False
    key = word.lower()
    if len(key) == 1:
        return key in ONE_LETTER_WORDS
    return bool(VOWELS & set(key))


def words_of(path):
    with open(path, encoding="utf-8") as f:
        for line in f:
            for w in re.findall(r"[^\W\d_]+", line.lower()):
                yield w


def reduced_affix_file(path):
    lines = open(AFF, encoding=ENCODING).read().split("\n")
    out, i = [], 0
    while i < len(lines):
        m = re.match(r"^PFX (\S) ([YN]) (\d+)\s*$", lines[i])
        if not m:
            out.append(lines[i])
            i += 1
            continue
        flag, n = m.group(1), int(m.group(3))
        body = lines[i + 1:i + 1 + n]
        i += 1 + n
        if flag in DROP_PREFIX_FLAGS:
            continue
        if flag in KEEP_PREFIXES:
            body = [b for b in body if b.split()[3] in KEEP_PREFIXES[flag]]
        out.append("PFX %s %s %d" % (flag, m.group(2), len(body)))
        out.extend(body)
    with open(path, "w", encoding=ENCODING) as f:
        f.write("\n".join(out))


# The suffix rules of flag T that make the second person plural of the imperative ("-kite",
# "-ite") and of the future ("-site", "-šite") from an infinitive.
REQUEST_ENDINGS = ("kite", "ite", "site", "šite")


# The suffix rules that make what a patient says of himself: the first person singular of the
# present (flag E: "guliu", "matau"; reflexive, flag O: "jaučiuosi"), of the past (flag P:
# "norėjau", "pamiršau"; O: "atsisėdausi") and of the future (flag T: "pasveiksiu").
STATEMENT_ENDINGS = {"E": ("u", "žiu", "čiu", "au"),
                     "O": ("uosi", "žiuosi", "čiuosi", "iausi", "žiausi", "čiausi", "ausi"),
                     "P": ("au", "iau", "žiau", "čiau"),
                     "T": ("siu", "šiu")}


def verb_affix_file(path, endings):
    """The affix file with only the suffix rules {flag: endings} (and the kept prefixes)."""
    lines = open(AFF, encoding=ENCODING).read().split("\n")
    out, i = [], 0
    while i < len(lines):
        m = re.match(r"^(PFX|SFX) (\S) ([YN]) (\d+)\s*$", lines[i])
        if not m:
            out.append(lines[i])
            i += 1
            continue
        kind, flag, n = m.group(1), m.group(2), int(m.group(4))
        body = lines[i + 1:i + 1 + n]
        i += 1 + n
        if kind == "SFX":
            if flag not in endings:
                continue
            body = [b for b in body if b.split()[3] in endings[flag]]
        elif flag in DROP_PREFIX_FLAGS:
            continue
        elif flag in KEEP_PREFIXES:
            body = [b for b in body if b.split()[3] in KEEP_PREFIXES[flag]]
        out.append("%s %s %s %d" % (kind, flag, m.group(3), len(body)))
        out.extend(body)
    with open(path, "w", encoding=ENCODING) as f:
        f.write("\n".join(out))


def verb_forms(tmp, name, entries, endings):
    """The forms unmunch makes of \a entries with only the suffix rules {flag: endings}."""
    aff = os.path.join(tmp, name + ".aff")
    dic = os.path.join(tmp, name + ".dic")
    verb_affix_file(aff, endings)
    with open(dic, "w", encoding=ENCODING) as f:
        f.write("%d\n%s\n" % (len(entries), "\n".join(entries)))
    return subprocess.run(["unmunch", dic, aff], capture_output=True,
                          check=True).stdout.decode(ENCODING).split()


def known(words):
    """The words the dictionary accepts (hunspell -G), as typed."""
    text = "\n".join(sorted(words)) + "\n"
    res = subprocess.run(["hunspell", "-d", DIC[:-4], "-G", "-i", "utf-8"], input=text,
                         capture_output=True, text=True, encoding="utf-8", check=True)
    return {w.strip() for w in res.stdout.splitlines() if w.strip()}


# A verb is three dictionary entries, its principal parts: the present ("nori", flag E), the
# past ("norėjo", flag P) and the infinitive ("norėti", flag T), with the same verbal prefix
# flags (the lowercase ones). hunspell -s gives a form's own part only ("noriu" -> "nori"),
# so "norėjau" would never join a lexicon whose corpus says "noriu".
VERB_PART_FLAGS = set("EPT")


def verb_key(line):
    """(first 3 letters, prefix flags) of a verb-part entry, or None."""
    word, _, flags = line.partition("/")
    if not VERB_PART_FLAGS & set(flags) or len(word) < 3:
        return None
    return word[:3].lower(), "".join(sorted(c for c in flags if c.islower()))


def stems(words):
    text = "\n".join(sorted(words)) + "\n"
    res = subprocess.run(["hunspell", "-d", DIC[:-4], "-s", "-i", "utf-8"], input=text,
                         capture_output=True, text=True, encoding="utf-8", check=True)
    found = set()
    for line in res.stdout.splitlines():
        parts = line.split()
        if len(parts) == 2:
            found.add(parts[1].lower())
        elif len(parts) == 1:
            found.add(parts[0].lower())  # unknown to the dictionary: the word itself
    return found


class CharModel:
    """Interpolated Witten-Bell character n-gram model over "^word$"."""

    def __init__(self, words, order=ORDER):
        self.order = order
        self.counts = collections.defaultdict(collections.Counter)
        self.alphabet = set("$")
        for w in words:
            s = "^" * (order - 1) + w + "$"
            self.alphabet.update(w)
            for i in range(order - 1, len(s)):
                for n in range(order):
                    self.counts[s[i - n:i]][s[i]] += 1
        self.stats = {h: (sum(d.values()), len(d)) for h, d in self.counts.items()}

    def prob(self, history, c):
        p = 1.0 / (len(self.alphabet) + 1)
        for n in range(0, self.order):
            h = history[len(history) - n:] if n else ""
            if n > len(history):
                break
            dist = self.counts.get(h)
            if not dist:
                break
            total, types = self.stats[h]
            lam = total / (total + types)
            p = lam * dist[c] / total + (1 - lam) * p
        return p

    def logprob(self, word):
        s = "^" * (self.order - 1) + word + "$"
        return sum(math.log(self.prob(s[i - self.order + 1:i], s[i]))
                   for i in range(self.order - 1, len(s)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--corpus", action="append", required=True, help="training corpus")
    ap.add_argument("--statements", type=int, default=30000,
                    help="most probable first person singular forms of any verb kept")
    ap.add_argument("--background", action="append", default=[],
                    help="general Lithuanian text (e.g. a UD treebank's sentences): its words "
                         "that the dictionary knows join the lexicon, and its word frequencies "
                         "share the priors")
    ap.add_argument("--background-weight", type=float, default=0.25,
                    help="share of the background text's relative frequency in each prior")
    ap.add_argument("--siblings", type=int, default=1,
                    help="1: also expand the other principal parts of the corpus's verbs")
    ap.add_argument("--out", required=True, help="lexicon to write (ARPA-style counts)")
    ap.add_argument("--forms", type=int, default=60000,
                    help="most probable forms of the corpus's words kept")
    ap.add_argument("--entries", type=int, default=40000,
                    help="most probable other dictionary entries kept (base forms)")
    ap.add_argument("--requests", type=int, default=30000,
                    help="most probable imperative/future 2nd person plural forms kept")
    args = ap.parse_args()
    for tool in ("hunspell", "unmunch"):
        if subprocess.run(["which", tool], capture_output=True).returncode != 0:
            sys.exit("make_lexicon.py: %s is missing (Debian hunspell, hunspell-tools)" % tool)
    if not os.path.exists(DIC):
        sys.exit("make_lexicon.py: %s is missing (Debian hunspell-lt)" % DIC)

    tokens = [w for path in args.corpus for w in words_of(path)]
    vocabulary = set(tokens)
    wanted = stems(vocabulary)
    entries = []
    others = {}
    infinitives = []
    verb_parts = collections.defaultdict(list)
    with open(DIC, encoding=ENCODING) as f:
        next(f)  # entry count
        for line in f:
            line = line.strip()
            word = line.split("/")[0]
            if not line:
                continue
            key = verb_key(line)
            if key:
                verb_parts[key].append(line)
            if word.lower() in wanted:
                entries.append(line)
            elif re.fullmatch(r"[^\W\d_]+", word) and patient_word(word):
                others.setdefault(word.lower(), word)
            flags = line.split("/")[1] if "/" in line else ""
            if word.endswith("ti") and "T" in flags:
                infinitives.append(line)
    if args.siblings:
        chosen = set(entries)
        for line in list(entries):
            key = verb_key(line)
            for sibling in verb_parts.get(key, []) if key else []:
                if sibling not in chosen:
                    chosen.add(sibling)
                    entries.append(sibling)
    background = collections.Counter(w for path in args.background for w in words_of(path))
    background_total = sum(background.values()) or 1
    background_words = ({w for w in known(background) if patient_word(w)} if background
                        else set())
    with tempfile.TemporaryDirectory() as tmp:
        aff = os.path.join(tmp, "lt.aff")
        dic = os.path.join(tmp, "lt.dic")
        reduced_affix_file(aff)
        with open(dic, "w", encoding=ENCODING) as f:
            f.write("%d\n%s\n" % (len(entries), "\n".join(entries)))
        res = subprocess.run(["unmunch", dic, aff], capture_output=True, check=True)
        requests = verb_forms(tmp, "requests", infinitives, {"T": REQUEST_ENDINGS})
        said = []
        if args.statements:
            verbs = sorted({line for lines in verb_parts.values() for line in lines})
            said = verb_forms(tmp, "statements", verbs, STATEMENT_ENDINGS)
    forms = {}
    for raw in res.stdout.decode(ENCODING).splitlines():
        w = raw.strip()
        if not w or not re.fullmatch(r"[^\W\d_]+", w) or not patient_word(w):
            continue
        key = w.lower()
        # Keep a capital only where the dictionary writes the word with one (names).
        if key not in forms or forms[key] != key:
            forms[key] = w if w != key and key not in forms else key
    for w in vocabulary:
        forms.setdefault(w, w)

    model = CharModel(tokens)
    beta = args.background_weight if background else 0.0

    def prior(k):
        """log of (1 - beta) * P_char(k) + beta * background frequency of k."""
        return math.log((1 - beta) * math.exp(model.logprob(k))
                        + beta * background[k] / background_total)

    scored = sorted(((prior(k), k) for k in forms), reverse=True)
    kept = scored[:args.forms]
    # Words of the corpus and the background words the dictionary knows are always in.
    kept_keys = {k for _, k in kept}
    kept += [(prior(w), w) for w in vocabulary if w not in kept_keys]
    kept_keys = {k for _, k in kept}
    for w in sorted(background_words):
        k = w.lower()
        if k not in kept_keys:
            kept.append((prior(k), k))
            kept_keys.add(k)
            forms[k] = others.get(k, forms.get(k, k))
    rest = sorted(((prior(k), k) for k in others if k not in kept_keys), reverse=True)
    for lp, k in rest[:args.entries]:
        kept.append((lp, k))
        forms[k] = others[k]
    kept_keys = {k for _, k in kept}
    asked = {w.lower() for w in requests
             if w.lower().endswith(REQUEST_ENDINGS) and re.fullmatch(r"[^\W\d_]+", w)}
    asked = sorted(((prior(k), k) for k in asked if k not in kept_keys), reverse=True)
    for lp, k in asked[:args.requests]:
        kept.append((lp, k))
        forms[k] = k
    kept_keys = {k for _, k in kept}
    endings = tuple(e for ends in STATEMENT_ENDINGS.values() for e in ends)
    said = {w.lower() for w in said if w.lower().endswith(endings)
            and re.fullmatch(r"[^\W\d_]+", w)}
    said = sorted(((prior(k), k) for k in said if k not in kept_keys), reverse=True)
    for lp, k in said[:args.statements]:
        kept.append((lp, k))
        forms[k] = k
    with open(args.out, "w", encoding="utf-8") as f:
        f.write("\\data\\\nngram 1=%d\n\n\\1-grams:\n" % len(kept))
        for lp, k in sorted(kept, key=lambda x: x[1]):
            f.write("%d %s\n" % (max(1, round(math.exp(lp) * 1e9)), forms[k]))
        f.write("\n\\end\\\n")
    print("%s: %d corpus words, %d of their dictionary entries, %d forms, %d background words; "
          "%d kept, with %d other entries, %d requests and %d statements"
          % (args.out, len(vocabulary), len(entries), len(forms), len(background_words),
             len(kept), min(len(rest), args.entries), min(len(asked), args.requests),
             min(len(said), args.statements)))


if __name__ == "__main__":
    main()
