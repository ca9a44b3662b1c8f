"""The rule-based planner (the paper's section IV-B): instruction → skill calls → atomic steps.

Each clause's verb phrase names a skill (verbs are declared in the library),
its noun phrases name objects, and clause order is call order. Meta skills
expand into atomic steps through the library's decomposition rules.
"""

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from functools import cache
from typing import Any

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedInput, UnexpectedToken
from lark.lexer import Lexer

from maniskill.library import RoleDef, SkillLibrary
from maniskill.plan.instruction_lexer import InstructionLexer
from maniskill.plan.instruction_words import InstructionWords, load_instruction_words
from maniskill.plan.plan_check import check_plan
from maniskill.plan.plan_errors import MissingArgument, UnparsableSpan
from maniskill.plan.program import AtomicStep, Program, SkillCall
from maniskill.resources import data_dir

#: The names of a scene's objects that a (plural or singular) name fits, in order.
SceneNames = Callable[[str], list[str]]

_DESCRIPTIONS = {
    "VERB": "a verb",
    "SEP": "the end of the clause",
    "AND": "'and'",
    "DET": "'the'",
    "QUANT": "'both' or 'all'",
    "POSS": "'s",
    "OF": "'of'",
    "PRONOUN": "'it'",
    "POSS_PRONOUN": "'its'",
    "PREP": "a destination ('into', 'on', ...)",
    "BY": "'by'",
    "WORD": "an object",
    "$END": "the end of the instruction",
}


class _PassThrough(Lexer):
    """Lark's side of our lexer: the tokens are classified before parsing."""

    def __init__(self, lexer_conf: Any) -> None:
        pass

    def lex(self, data: Any) -> Iterator[Token]:  # type: ignore[override]
        yield from data


@cache
def _parser() -> Lark:
    grammar = (data_dir("grammar") / "instruction.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", lexer=_PassThrough)


@dataclass(frozen=True)
class _Object:
    name: str
    hints: tuple[str, ...] = ()
    quantifier: Token | None = None  # "both", "all": the name stands for several objects


@dataclass
class _Clause:
    verb: Token
    objects: list[_Object] | None = None  # None: none named; a pronoun gives the last ones
    pronoun: Token | None = None
    destination: _Object | None = None
    destination_pronoun: Token | None = None
    destination_token: Token | None = None
    hints: list[str] = field(default_factory=list)


def _words(tree: Tree[Token]) -> str:
    return " ".join(str(t) for t in tree.children if isinstance(t, Token))


def _object(tree: Tree[Token]) -> _Object:
    if tree.data == "part_of":
        _, part, _, inner = tree.children
        assert isinstance(part, Tree) and isinstance(inner, Tree)
        base = _object(inner)
        return _Object(base.name, (_words(part), *base.hints))
    quantifier, _, noun, _, part = tree.children
    assert isinstance(noun, Tree)
    return _Object(_words(noun), (_words(part),) if isinstance(part, Tree) else (),
                   quantifier if isinstance(quantifier, Token) else None)


def _clause(text: str, tree: Tree[Token]) -> _Clause:
    verb, held, *modifiers = tree.children
    assert isinstance(verb, Token)
    clause = _Clause(verb)
    if isinstance(held, Tree):
        if held.data == "pronoun":
            clause.pronoun = held.children[0]  # type: ignore[assignment]
        elif held.data == "objects":
            clause.objects = [_object(o) for o in held.children if isinstance(o, Tree)]
        else:
            clause.objects = [_object(held)]
    for modifier in modifiers:
        assert isinstance(modifier, Tree)
        if modifier.data == "hint":
            noun = modifier.children[-1]
            assert isinstance(noun, Tree)
            clause.hints.append(_words(noun))
            continue
        prep, what = modifier.children
        assert isinstance(prep, Token) and isinstance(what, Tree)
        if clause.destination_token is not None:
            raise UnparsableSpan(
                text, prep.column or 1, str(prep), "a clause has one destination; this is a second"
            )
        clause.destination_token = prep
        if what.data == "pronoun":
            clause.destination_pronoun = what.children[0]  # type: ignore[assignment]
        else:
            clause.destination = _object(what)
    return clause


@dataclass
class Planner:
    """Plans instructions against one library (its verbs, roles and rules)."""

    library: SkillLibrary
    words: InstructionWords = field(default_factory=load_instruction_words)

    def __post_init__(self) -> None:
        self.verbs = dict(self.library.verbs())
        self.lexer = InstructionLexer(self.words, self.verbs)

    def _roles(self, skill: str) -> tuple[RoleDef, ...]:
        if skill in self.library.meta:
            return self.library.meta[skill].roles
        return self.library.atomic[skill].roles

    def plan(self, instruction: str, scene: SceneNames | None = None) -> Program:
        """The calls and atomic steps of `instruction`; `scene` (the names of a scene's
        objects that a name fits) says which objects "both cones" or "all the legos" are.

        Raises:
            UnknownVerb: a clause starts with no skill's verb (lists the known ones).
            UnparsableSpan: words the grammar does not accept, with their column.
            MissingArgument: a call without the object or destination its skill needs.
            ImpossiblePlan: a step the steps before it leave impossible (see `check_plan`).
        """
        text = " ".join(instruction.split())
        if not text:
            raise UnparsableSpan(instruction, 1, "", "the instruction is empty")
        try:
            tokens = self.lexer.tokens(text)
            tree = _parser().parse(tokens)
        except UnexpectedToken as error:
            raise self._unexpected(text, error) from None
        except UnexpectedInput as error:
            raise UnparsableSpan(text, len(text) + 1, "", str(error)) from None
        calls = self._calls(text, [c for c in tree.children if isinstance(c, Tree)], scene)
        checked = check_plan(text, calls, self.library, self._expand,
                             self._verb_skill(self.words.take_verb),
                             self._verb_skill(self.words.put_down_verb))
        return Program(text, checked.calls, checked.atomic, checked.states)

    def _verb_skill(self, verb: str) -> str | None:
        """The skill that declares `verb` (instruction_words.yaml's `take_verb`,
        `put_down_verb`), None where the library has none."""
        return self.verbs.get(verb)

    def _unexpected(self, text: str, error: UnexpectedToken) -> UnparsableSpan:
        expected = sorted({_DESCRIPTIONS.get(e, e) for e in error.expected})
        token = error.token
        if token.type == "$END":
            return UnparsableSpan(
                text,
                len(text) + 1,
                "",
                f"the instruction ends early; expected {' or '.join(expected)}",
            )
        return UnparsableSpan(
            text,
            token.column or 1,
            str(token),
            f"cannot parse {str(token)!r} here; expected {' or '.join(expected)}",
        )

    def _several(self, text: str, obj: _Object, scene: SceneNames | None) -> list[_Object]:
        """`obj` as the scene's objects it stands for ("both cones": the two cones)."""
        quantifier = obj.quantifier
        if quantifier is None:
            return [obj]
        said = f"{quantifier} {obj.name}"
        if scene is None:
            raise MissingArgument(text, quantifier.column or 1, str(quantifier),
                                  f"{said!r} names several objects, and which they are "
                                  "depends on the scene: give one (--scene)")
        names = scene(obj.name)
        wanted = self.words.quantifiers[str(quantifier)]
        if not names or (wanted is not None and len(names) != wanted):
            count = f"{wanted} objects" if wanted is not None else "objects"
            raise MissingArgument(text, quantifier.column or 1, str(quantifier),
                                  f"{said!r} needs {count} that fit '{obj.name}'; the scene "
                                  f"has {len(names)}{': ' if names else ''}{', '.join(names)}")
        return [_Object(n, obj.hints) for n in names]

    def _calls(self, text: str, clauses: list[Tree[Token]],
               scene: SceneNames | None = None) -> list[SkillCall]:
        calls: list[SkillCall] = []
        last: list[_Object] = []
        for tree in clauses:
            clause = _clause(text, tree)
            if clause.objects is not None:
                clause.objects = [o for obj in clause.objects
                                  for o in self._several(text, obj, scene)]
            verb = str(clause.verb)
            skill = self.verbs[verb]
            roles = self._roles(skill)
            names = [r.name for r in roles]
            if clause.objects is not None:
                objects = clause.objects
            elif clause.pronoun is not None or last:
                objects = last
            else:
                objects = []
            if not objects and roles and not roles[0].optional:
                raise MissingArgument(
                    text,
                    clause.verb.column or 1,
                    verb,
                    f"{verb!r} ({skill}) needs an object, and no earlier one can stand in",
                )
            hints = list(clause.hints)
            target = self._target(text, clause, last)
            destination_skill: str | None = None
            if target is not None and target.name in self.words.locations:
                prep = str(clause.destination_token)
                hints.append(f"{prep} the {target.name}")
                target = None
            if target is not None and names[:1] == ["target"]:
                raise UnparsableSpan(
                    text,
                    clause.destination_token.column or 1,  # type: ignore[union-attr]
                    str(clause.destination_token),
                    f"{verb!r} ({skill}) takes no destination",
                )
            if target is not None and "target" not in names:
                destination_skill = self.verbs.get(self.words.destination_verb)
                if destination_skill is None or names[:1] != ["held"]:
                    raise UnparsableSpan(
                        text,
                        clause.destination_token.column or 1,  # type: ignore[union-attr]
                        str(clause.destination_token),
                        f"{verb!r} ({skill}) takes no destination",
                    )
            needs_target = any(r.name == "target" and not r.optional for r in roles)
            if needs_target and target is None and names[0] == "held":
                raise MissingArgument(
                    text,
                    clause.verb.column or 1,
                    verb,
                    f"{verb!r} ({skill}) needs a destination, e.g. '{verb} ... into the box'",
                )
            for obj in objects or [None]:  # type: ignore[list-item]
                call_hints = tuple(dict.fromkeys([*(obj.hints if obj else ()), *hints]))
                name = obj.name if obj else None
                if names[:1] == ["target"]:
                    calls.append(SkillCall(skill, None, name, call_hints))
                elif destination_skill is not None:
                    calls.append(SkillCall(skill, name, None, call_hints))
                    calls.append(
                        SkillCall(
                            destination_skill, name, target.name if target else None, call_hints
                        )
                    )
                else:
                    calls.append(
                        SkillCall(skill, name, target.name if target else None, call_hints)
                    )
            if objects:
                last = [_Object(o.name) for o in objects]
        return calls

    def _target(self, text: str, clause: _Clause, last: list[_Object]) -> _Object | None:
        if clause.destination is not None:
            return clause.destination
        if clause.destination_pronoun is not None:
            if len(last) != 1:
                pronoun = clause.destination_pronoun
                raise MissingArgument(
                    text,
                    pronoun.column or 1,
                    str(pronoun),
                    f"{str(pronoun)!r} must name exactly one earlier object",
                )
            return last[0]
        return None

    def _expand(self, calls: list[SkillCall], first: int = 0) -> Iterator[AtomicStep]:
        for number, call in enumerate(calls, start=first):
            values = {"held": call.held, "target": call.target}
            meta = self.library.meta.get(call.skill)
            steps = self.library.expand(call.skill)
            skills = [s.skill for s in steps]
            for index, step in enumerate(steps):
                bound = {param: values[arg] for param, arg in step.bindings}
                yield AtomicStep(
                    skill=step.skill,
                    held=bound.get("held"),
                    target=bound.get("target"),
                    hints=call.hints,
                    call=number,
                    meta=meta.name if meta else None,
                    index=index,
                    mode=step.mode,
                    downstream=tuple(skills[index + 1 :]),
                )


def plan_instruction(instruction: str, library: SkillLibrary,
                     scene: SceneNames | None = None) -> Program:
    """Plans one instruction against `library` (see `Planner.plan`)."""
    return Planner(library).plan(instruction, scene)
