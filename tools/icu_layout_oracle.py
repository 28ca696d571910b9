#!/usr/bin/env python3
"""ICU's line breaks and bidi runs for casteljau's text-layout tests: an independent
implementation's answers, generated once and committed (tests/fixtures/text-layout/icu.txt),
never at test time.

    apt-get install python3-icu        # ICU 72.1 (Unicode 15.0) when this was run
    /usr/bin/python3 tools/icu_layout_oracle.py tests/fixtures/text-layout/icu.txt

One line per paragraph, tab-separated: a name, the text as hex UTF-8, ICU's line-break
opportunities (BreakIterator.createLineInstance, en_US) as UTF-8 byte offsets, comma-separated
(the end of the text included), the paragraph's base level (auto: the first strong character),
and its visual runs (Bidi.getVisualRun, the whole paragraph as one line) as
START-END:DIRECTION in visual order, byte offsets, L or R.
"""
import sys

import icu

PARAGRAPHS = [
    ("mixed", "Hello مرحبا بالعالم — שלום עולם."),
    ("digits-brackets", "Price (السعر): 123.45 ₪ [שקל] and 67%."),
    ("rtl-first", "שלום (world) 2024, עולם!"),
    ("arabic-numbers", "العدد ١٢٣ و 456 في (القائمة)."),
    ("chinese", "这是一个很长的中文句子，用来测试换行是否正确。"),
    ("japanese", "日本語の文章は、スペースなしで折り返す必要があります。「引用」も。"),
    ("url", "See https://example.com/a/very/long/path?query=1&b=2 for details."),
    ("hyphens", "A well-known state-of-the-art e-mail re-examination."),
    ("closing-punctuation", "Words (in brackets) end here! And “quoted” text? Yes: done."),
    ("combining", "Cafe\u0301 nai\u0308ve re\u0301sume\u0301 a\u0300 la carte."),
    ("emoji", "Family 👨‍👩‍👧‍👦 and flags 🇫🇷🇩🇪 with skin 👍🏽 tones."),
    ("spaces", "Trailing   spaces   hang    at   line   ends."),
    ("thai", "ภาษาไทยไม่มีช่องว่างระหว่างคำ"),
]


def utf8_offsets(text):
    """UTF-16 code unit offset -> UTF-8 byte offset."""
    table, u16, u8 = {0: 0}, 0, 0
    for ch in text:
        u16 += 2 if ord(ch) > 0xFFFF else 1
        u8 += len(ch.encode("utf-8"))
        table[u16] = u8
    return table


def main():
    out = open(sys.argv[1], "w")
    out.write(f"# ICU {icu.ICU_VERSION} (Unicode {icu.UNICODE_VERSION}), written by tools/icu_layout_oracle.py\n")
    for name, text in PARAGRAPHS:
        to8 = utf8_offsets(text)
        bi = icu.BreakIterator.createLineInstance(icu.Locale("en_US"))
        bi.setText(text)
        breaks = [to8[b] for b in bi if b > 0]
        bidi = icu.Bidi()
        bidi.setPara(icu.UnicodeString(text), icu.Bidi.DEFAULT_LTR)  # the first strong character decides
        level = bidi.getParaLevel()
        runs = []
        for i in range(bidi.countRuns()):
            start, length, direction = bidi.getVisualRun(i)
            runs.append(f"{to8[start]}-{to8[start + length]}:{'R' if direction == 1 else 'L'}")
        out.write("\t".join([name, text.encode("utf-8").hex(), ",".join(map(str, breaks)), str(level), " ".join(runs)]) + "\n")


if __name__ == "__main__":
    main()
