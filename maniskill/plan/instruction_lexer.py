"""Splits an instruction into the classified tokens grammar/instruction.lark expects.

Verbs come from the skill library and are recognised only where a clause
starts; a verb's particle may close its clause ("put it down" is "put down");
"and" becomes a clause separator only where a verb follows it, and otherwise
joins objects. Columns are 1-based character positions.
"""

import re
from collections.abc import Mapping

from lark import Token

from maniskill.plan.instruction_words import InstructionWords
from maniskill.plan.plan_errors import UnknownVerb, UnparsableSpan

_RAW = re.compile(
    r"(?P<word>[A-Za-z0-9]+(?:[-_][A-Za-z0-9]+)*)(?P<poss>['\u2019]s\b)?"
    r"|(?P<punct>[,.;!?])"
    r"|(?P<space>\s+)"
    r"|(?P<other>.)"
)


def _raw_tokens(instruction: str) -> list[tuple[str, str, int]]:
    """(kind, text, column) for words, possessives and punctuation."""
    out: list[tuple[str, str, int]] = []
    for match in _RAW.finditer(instruction):
        column = match.start() + 1
        if match.group("word"):
            out.append(("word", match.group("word").lower(), column))
            if match.group("poss"):
                out.append(("poss", "'s", match.start("poss") + 1))
        elif match.group("punct"):
            out.append(("punct", match.group("punct"), column))
        elif match.group("other"):
            raise UnparsableSpan(
                instruction,
                column,
                match.group("other"),
                f"unexpected character {match.group('other')!r}",
            )
    return out


class InstructionLexer:
    """Classifies the words of instructions for one library's verbs."""

    def __init__(self, words: InstructionWords, verbs: Mapping[str, str]) -> None:
        self.words = words
        self.verbs = verbs
        self.verb_phrases = sorted((tuple(v.split()) for v in verbs), key=len, reverse=True)

    def _match(
        self,
        raw: list[tuple[str, str, int]],
        i: int,
        phrases: list[tuple[str, ...]] | tuple[tuple[str, ...], ...],
    ) -> tuple[str, ...] | None:
        for phrase in phrases:
            end = i + len(phrase)
            if end <= len(raw) and all(
                raw[i + k][0] == "word" and raw[i + k][1] == phrase[k] for k in range(len(phrase))
            ):
                return phrase
        return None

    def _starts_clause(self, raw: list[tuple[str, str, int]], i: int) -> bool:
        """Whether a verb or a clause separator stands at `i` (fillers skipped)."""
        while i < len(raw) and raw[i][0] == "word" and raw[i][1] in self.words.fillers:
            if self._match(raw, i, self.verb_phrases):
                return True
            i += 1
        if i >= len(raw) or raw[i][0] == "punct":
            return True
        return bool(
            self._match(raw, i, self.verb_phrases)
            or self._match(raw, i, self.words.clause_separators)
        )

    def _clause_end(self, raw: list[tuple[str, str, int]], i: int) -> int:
        """The index where the clause that goes on at `i` ends (punctuation, a clause
        separator, "and" before a verb, or the end)."""
        while i < len(raw):
            kind, text = raw[i][:2]
            if kind == "punct" or self._match(raw, i, self.words.clause_separators):
                return i
            if text == "and" and self._starts_clause(raw, i + 1):
                return i
            i += 1
        return i

    def _separated(self, raw: list[tuple[str, str, int]], verb: tuple[str, ...],
                   after: int) -> tuple[tuple[str, ...], int] | None:
        """A longer verb whose last word closes the clause after `verb` ("put it down"):
        the phrase and the index of that word, or None."""
        last = self._clause_end(raw, after) - 1
        if last <= after or raw[last][0] != "word":
            return None
        longer = (*verb, raw[last][1])
        return (longer, last) if longer in self.verb_phrases else None

    def tokens(self, instruction: str) -> list[Token]:
        """The classified tokens of `instruction`.

        Raises:
            UnknownVerb: a clause starts with a word that is no skill's verb.
            UnparsableSpan: a character that no instruction uses.
        """
        raw = _raw_tokens(instruction)
        out: list[Token] = []
        clause_start = True
        particles: set[int] = set()  # words that closed a verb's clause ("down")
        i = 0

        def emit(kind: str, value: str, column: int, width: int) -> None:
            out.append(
                Token(
                    kind,
                    value,
                    start_pos=column - 1,
                    line=1,
                    column=column,
                    end_line=1,
                    end_column=column + width,
                )
            )

        while i < len(raw):
            kind, text, column = raw[i]
            if i in particles:
                i += 1
                continue
            if kind == "punct":
                if text == "," and not self._starts_clause(raw, i + 1):
                    # "the pen, the marker and the brush": a comma in a list of objects.
                    emit("AND", text, column, 1)
                else:
                    emit("SEP", text, column, 1)
                    clause_start = True
                i += 1
                continue
            if kind == "poss":
                emit("POSS", text, column, 2)
                i += 1
                continue
            separator = self._match(raw, i, self.words.clause_separators)
            if separator:
                emit("SEP", " ".join(separator), column, len(" ".join(separator)))
                clause_start, i = True, i + len(separator)
                continue
            opener = self._match(raw, i, self.words.clause_openers) if clause_start else None
            if opener:  # "first, pick ...": it says nothing the order does not
                i += len(opener)
                while i < len(raw) and raw[i] == ("punct", ",", raw[i][2]):
                    i += 1
                continue
            verb = self._match(raw, i, self.verb_phrases) if clause_start else None
            if verb:
                separated = self._separated(raw, verb, i + len(verb))
                if separated is not None:
                    particles.add(separated[1])
                    emit("VERB", " ".join(separated[0]), column, len(" ".join(verb)))
                    clause_start, i = False, i + len(verb)
                    continue
                phrase = " ".join(verb)
                emit("VERB", phrase, column, len(phrase))
                clause_start, i = False, i + len(verb)
                continue
            if text in self.words.fillers:
                i += 1
                continue
            if clause_start:
                raise UnknownVerb(instruction, column, text, sorted(self.verbs))
            if text == "and":
                rest = [r for r in raw[i + 1 :] if r[0] != "punct"]
                if not rest:
                    raise UnparsableSpan(instruction, column, text,
                                         "a trailing 'and' joins nothing; say what follows it")
                if self._starts_clause(raw, i + 1):
                    emit("SEP", text, column, 3)
                    clause_start = True
                else:
                    emit("AND", text, column, 3)
                i += 1
                continue
            preposition = self._match(raw, i, self.words.destination_prepositions)
            if preposition:
                phrase = " ".join(preposition)
                emit("PREP", phrase, column, len(phrase))
                i += len(preposition)
                continue
            if text in self.words.quantifiers:
                emit("QUANT", text, column, len(text))
            elif text in self.words.determiners:
                emit("DET", text, column, len(text))
            elif text in self.words.pronouns:
                emit("PRONOUN", text, column, len(text))
            elif text in self.words.possessive_pronouns:
                emit("POSS_PRONOUN", text, column, len(text))
            elif text == "by":
                emit("BY", text, column, 2)
            elif text == "of":
                emit("OF", text, column, 2)
            else:
                emit("WORD", text, column, len(text))
            i += 1
        return out
