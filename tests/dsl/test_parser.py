"""The parser: every construct becomes the expected node, errors carry positions."""

from pathlib import Path

import pytest

from maniskill.dsl import ast
from maniskill.dsl.diagnostics import DslInputError, DslSyntaxError
from maniskill.dsl.parser import parse_file, parse_text
from maniskill.dsl.source_reader import MAX_SOURCE_BYTES, SourceText, decode_source, read_source


def parse(text: str, path: str = "t.skill") -> ast.SourceFile:
    return parse_text(SourceText(path, text))


def syntax_errors(text: str) -> list[str]:
    with pytest.raises(DslSyntaxError) as caught:
        parse(text)
    return [f"{d.pos.line}:{d.pos.col}: {d.message}" for d in caught.value.diagnostics]


def I(name: str) -> ast.Ident:  # noqa: E743 - short for the many expected names
    return ast.Ident(name)


def test_predicate_with_and_without_params() -> None:
    file = parse('predicate above(object, target) "over it" = sensed\n'
                 'predicate free() "empty" = holds(nothing)\n')
    assert file.declarations == (
        ast.PredicateDecl(I("above"), (I("object"), I("target")), "over it",
                          ast.PredicateMeaning(I("sensed"), None)),
        ast.PredicateDecl(I("free"), (), "empty", ast.PredicateMeaning(I("holds"), I("nothing"))),
    )


def test_class_tables_keep_units_as_written() -> None:
    file = parse(
        "offset class close = 0.15 .. 0.35 x, floor 1 cm, ceiling 0.05 m\n"
        "tolerance class precise = position 2 .. 5 mm, orientation 2 .. 5 deg\n"
    )
    offset, tolerance = file.declarations
    assert offset == ast.OffsetClass(
        I("close"), 0.15, 0.35, ast.Quantity(1.0, "cm"), ast.Quantity(0.05, "m")
    )
    assert offset.floor.si == pytest.approx(0.01)
    assert tolerance == ast.ToleranceClass(
        I("precise"), ast.QuantityRange(2.0, 5.0, "mm"), ast.QuantityRange(2.0, 5.0, "deg")
    )
    assert tolerance.position.si == pytest.approx((0.002, 0.005))


def test_atomic_skill_with_every_field_and_stage_form() -> None:
    file = parse(
        """atomic skill MoveTo(held, target?) {
  contact: none
  arms: single
  modes: lift | above
  verbs: "move", "carry \\"it\\""
  pre: holding(held), not free
  post: above(held, target)
  stage up when lift {
    primitive: lift(direction: world_up)
    offset: ? of held.height
    tolerance: ?
  }
  stage turn {
    primitive: rotate_about(axis: surface_normal(p), angle: -120 deg, pivot: keypoint(p))
    offset: none
    tolerance: precise
    gripper: close
  }
}
"""
    )
    (skill,) = file.declarations
    assert isinstance(skill, ast.AtomicSkill)
    assert skill.roles == (ast.Role(I("held"), False), ast.Role(I("target"), True))
    assert [f.key for f in skill.fields] == ["contact", "arms", "modes", "verbs", "pre", "post"]
    verbs = skill.get("verbs")
    assert verbs is not None and verbs.values == ("move", 'carry "it"')
    pre = skill.get("pre")
    assert pre is not None and pre.values == (
        ast.Condition(I("holding"), (I("held"),), False),
        ast.Condition(I("free"), (), True),
    )
    up, turn = skill.stages
    assert up.mode == I("lift")
    assert up.fields == (
        ast.StageField(
            "primitive",
            ast.PrimitiveCall(
                I("lift"), (ast.PrimitiveArg(I("direction"), ast.Symbol(I("world_up"), ())),)
            ),
        ),
        ast.StageField("offset", ast.ScaledOffset(ast.Hole(), I("held"), I("height"))),
        ast.StageField("tolerance", ast.Hole()),
    )
    primitive = turn.get("primitive")
    assert primitive is not None and primitive.value == ast.PrimitiveCall(
        I("rotate_about"),
        (
            ast.PrimitiveArg(I("axis"), ast.Symbol(I("surface_normal"), (I("p"),))),
            ast.PrimitiveArg(I("angle"), ast.Quantity(-120.0, "deg")),
            ast.PrimitiveArg(I("pivot"), ast.Symbol(I("keypoint"), (I("p"),))),
        ),
    )
    assert turn.get("offset") == ast.StageField("offset", ast.OffsetNone())
    assert turn.get("gripper") == ast.StageField("gripper", I("close"))


def test_meta_skill_rule_with_modes_and_verbs() -> None:
    (meta,) = parse(
        "meta skill Pour(held, target) = Grasp(held) -> MoveTo(held, @above target) "
        '-> Rotate(held, @tilt)\n  verbs: "pour", "empty"\n'
    ).declarations
    assert meta == ast.MetaSkill(
        I("Pour"),
        (ast.Role(I("held"), False), ast.Role(I("target"), False)),
        (
            ast.Call(I("Grasp"), (ast.CallArg(I("held"), None),)),
            ast.Call(
                I("MoveTo"),
                (ast.CallArg(I("held"), None), ast.CallArg(I("above"), I("target"), marked=True)),
            ),
            ast.Call(I("Rotate"), (ast.CallArg(I("held"), None),
                                   ast.CallArg(I("tilt"), None, marked=True))),
        ),
        ("pour", "empty"),
        fields=(ast.SkillField("verbs", ("pour", "empty")),),
    )


def test_meta_skill_without_verbs() -> None:
    (meta,) = parse("meta skill Pick(held) = Grasp(held)\n").declarations
    assert isinstance(meta, ast.MetaSkill) and meta.verbs == ()


def test_contract_with_every_normal_form() -> None:
    file = parse(
        """contract Grasp {
  keypoint left on held: ?
  keypoint right on held: "the other side"
  normal: ? tolerance 20 deg
}
contract Rotate { normal: 30 .. 60 deg from world_z tolerance 5 deg }
contract Press { normal: upright tolerance 0.2 rad }
contract Release { normal: none }
""",
        "t.contract",
    )
    grasp, rotate, press, release = file.declarations
    assert grasp == ast.Contract(
        I("Grasp"),
        (
            ast.Keypoint(I("left"), I("held"), ast.Hole()),
            ast.Keypoint(I("right"), I("held"), "the other side"),
        ),
        (ast.NormalConstraint(ast.Hole(), ast.Quantity(20.0, "deg")),),
    )
    assert rotate == ast.Contract(
        I("Rotate"),
        (),
        (
            ast.NormalConstraint(
                ast.RangeNormal(ast.QuantityRange(30.0, 60.0, "deg"), I("world_z")),
                ast.Quantity(5.0, "deg"),
            ),
        ),
    )
    assert isinstance(press, ast.Contract)
    assert press.normals[0].tolerance is not None
    assert press.normals[0].tolerance.si == pytest.approx(11.459, abs=1e-3)
    assert release == ast.Contract(
        I("Release"), (), (ast.NormalConstraint(ast.NamedNormal(I("none")), None),)
    )


def test_nodes_carry_their_source_positions() -> None:
    file = parse("\n\ncontract Grasp {\n  keypoint left on held: ?\n  normal: none\n}\n")
    (contract,) = file.declarations
    assert isinstance(contract, ast.Contract)
    assert (contract.pos.line, contract.pos.col) == (3, 1)
    assert (contract.skill.pos.line, contract.skill.pos.col) == (3, 10)
    keypoint = contract.keypoints[0]
    assert (keypoint.pos.line, keypoint.pos.col, keypoint.label.pos.col) == (4, 3, 12)
    assert (contract.end_pos.line, contract.end_pos.col) == (6, 1)
    assert str(keypoint.role.pos) == "t.skill:4:20"


def test_comments_are_collected_with_positions_and_ignored_by_equality() -> None:
    plain = parse('predicate free() "empty" = sensed\n')
    commented = parse('# why\npredicate free() "empty" = sensed  # trailing\n')
    assert [(c.text, c.pos.line) for c in commented.comments] == [
        ("# why", 1),
        ("# trailing", 2),
    ]
    assert plain.declarations == commented.declarations


def test_empty_file_defines_nothing() -> None:
    assert parse("").declarations == ()
    assert parse("# only a comment\n\n").declarations == ()


def test_syntax_error_message_and_position() -> None:
    assert syntax_errors("atomic skill X( {\n}\n") == [
        "1:17: unexpected '{'; expected one of ')', a name"
    ]


def test_unexpected_character() -> None:
    assert syntax_errors('predicate free() "x" = sensed\npredicate $\n') == [
        "2:11: unexpected character '$'; expected a name"
    ]


def test_unexpected_end_of_file() -> None:
    assert syntax_errors("contract Grasp {\n  normal: none\n") == [
        "3:1: unexpected end of file; expected one of 'keypoint', 'normal', 'tolerance', '}'"
    ]


def test_every_syntax_error_of_a_file_is_reported() -> None:
    text = (
        "atomic skill A( {\n}\n"
        'predicate ok() "fine" = sensed\n'
        "contract B { normal upright }\n"
        "meta skill C(held) = D(held) ->\n"
    )
    assert syntax_errors(text) == [
        "1:17: unexpected '{'; expected one of ')', a name",
        "4:21: unexpected 'upright'; expected ':'",
        "6:1: unexpected end of file; expected a name",
    ]


def test_unterminated_string() -> None:
    assert syntax_errors('predicate free() "empty\n') == [
        '1:18: unexpected character \'"\'; expected a "quoted string"'
    ]


def test_deep_nesting_is_a_syntax_error_not_a_crash() -> None:
    errors = syntax_errors("atomic skill A() {" + "{" * 5000 + "}" * 5000 + "}\n")
    assert errors == [
        "1:19: unexpected '{'; expected one of 'arms', 'contact', 'modes', 'need', 'post', "
        "'pre', 'stage', 'verbs', '}'"
    ]
    nested_calls = "meta skill A(held) = " + "B(" * 3000 + ")" * 3000 + "\n"
    assert syntax_errors(nested_calls) == ["1:25: unexpected '('; expected one of ')', ',', a name"]


def test_binary_file_is_refused_at_the_nul_byte() -> None:
    with pytest.raises(DslInputError) as caught:
        decode_source("b.skill", b'predicate a() "x" = sensed\nab\x00cd')
    (d,) = caught.value.diagnostics
    assert (d.pos.line, d.pos.col, d.message) == (2, 3, "binary file (NUL byte); expected text")


def test_non_utf8_is_refused_at_the_bad_byte() -> None:
    with pytest.raises(DslInputError) as caught:
        decode_source("b.skill", b'predicate a() "caf\xe9" = sensed\n')
    (d,) = caught.value.diagnostics
    assert (d.pos.line, d.pos.col) == (1, 19)
    assert d.message == "invalid UTF-8 byte 0xe9; sources must be UTF-8"


def test_oversized_file_is_refused_before_reading(tmp_path: Path) -> None:
    big = tmp_path / "big.skill"
    big.write_bytes(b"#" * (MAX_SOURCE_BYTES + 1))
    with pytest.raises(DslInputError) as caught:
        read_source(big)
    (d,) = caught.value.diagnostics
    assert d.message == (
        "file is 1,000,001 bytes; sources are limited to 1,000,000 bytes and this one was "
        "not parsed"
    )


def test_utf8_byte_order_mark_is_accepted(tmp_path: Path) -> None:
    path = tmp_path / "bom.skill"
    path.write_bytes(b'\xef\xbb\xbfpredicate free() "empty" = sensed\n')
    assert len(parse_file(path).declarations) == 1


def test_rendered_diagnostic_shows_line_and_caret() -> None:
    with pytest.raises(DslSyntaxError) as caught:
        parse("contract B { normal upright }\n", "c.contract")
    assert caught.value.render() == (
        "c.contract:1:21: error: unexpected 'upright'; expected ':'\n"
        "    contract B { normal upright }\n"
        "                        ^\n"
        "1 error"
    )
