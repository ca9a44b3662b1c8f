"""Filling into artifacts: stable paths, the cache, determinism, validation."""

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
import yaml

from maniskill.artifacts.filled_skill import InvalidArtifact, load_filled
from maniskill.artifacts.filled_skill_schema import filled_skill_schema
from maniskill.dsl.loader import load_library
from maniskill.exceptions import FillError
from maniskill.fill.agent import AgentAnswer
from maniskill.fill.fill_request import FillRequest
from maniskill.fill.filler import ArtifactInTheWay, fill, request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import AtomicSkillDef, SkillLibrary
from maniskill.resources import data_dir


@pytest.fixture(scope="module")
def library() -> SkillLibrary:
    return load_library([data_dir("skills"), data_dir("contracts")]).library


@dataclass
class CountingAgent:
    """The offline agent, counting calls; optionally corrupting its contract."""

    inner: OfflineAgent = field(default_factory=OfflineAgent)
    name: str = "offline"
    model: str | None = None
    calls: int = 0
    corrupt: bool = False

    def prompt_digest(self, skill: AtomicSkillDef, request: FillRequest) -> str:
        return self.inner.prompt_digest(skill, request)

    def fill_contract(self, skill: AtomicSkillDef, request: FillRequest) -> AgentAnswer:
        self.calls += 1
        answer = self.inner.fill_contract(skill, request)
        if self.corrupt:
            answer.data["normal"] = {"constraint": "diagonal"}
        return answer

    def fill_skill(
        self,
        skill: AtomicSkillDef,
        contract: dict[str, Any],
        request: FillRequest,
        library: SkillLibrary,
    ) -> AgentAnswer:
        self.calls += 1
        return self.inner.fill_skill(skill, contract, request, library)


def test_fill_writes_a_valid_artifact_at_a_stable_path(
    library: SkillLibrary, tmp_path: Path
) -> None:
    request = request_for_step(library, "Grasp", "black cup", meta="Pour")
    result = fill(request, library, OfflineAgent(), tmp_path)
    assert result.path == tmp_path / "Grasp" / request.file_name()
    assert result.path.name.startswith("black-cup--")
    assert result.cache == "miss"
    document = load_filled(result.path, filled_skill_schema(library))
    assert document["metadata"]["context"] == {
        "meta": "Pour",
        "index": 0,
        "downstream": ["MoveTo(held, @above target)", "Rotate(held, @tilt target)"],
        "hints": [],
    }
    assert document["provenance"]["kappa_source"] == "name"
    assert document["provenance"]["tokens"] == {"contract": 0, "skill": 0}


def test_same_inputs_hit_the_cache_and_leave_the_file_byte_identical(
    library: SkillLibrary, tmp_path: Path
) -> None:
    agent = CountingAgent()
    request = request_for_step(library, "Grasp", "red lego", meta="Pick", hints=("yellow part",))
    first = fill(request, library, agent, tmp_path)
    before = first.path.read_bytes()
    assert agent.calls == 2
    second = fill(request, library, agent, tmp_path)
    assert (second.cache, agent.calls, second.tokens) == ("hit", 2, {"contract": 0, "skill": 0})
    first.path.unlink()
    third = fill(request, library, CountingAgent(), tmp_path)
    assert third.cache == "miss"
    assert third.path.read_bytes() == before


def test_different_contexts_never_share_a_file(library: SkillLibrary, tmp_path: Path) -> None:
    requests = [
        request_for_step(library, "Grasp", "cup", meta="Pour"),
        request_for_step(library, "Grasp", "cup", meta="Pour", ablation="a2"),
        request_for_step(library, "Grasp", "cup", meta="Pick"),
        request_for_step(library, "Grasp", "cup", meta="Pick", hints=("handle",)),
        request_for_step(library, "Grasp", "cup"),
        request_for_step(library, "MoveTo", "cup", meta="Place", target="box"),
        request_for_step(library, "MoveTo", "cup", meta="Place", target="bowl"),
    ]
    paths = {fill(r, library, OfflineAgent(), tmp_path).path for r in requests}
    assert len(paths) == len(requests)


def test_a_changed_kappa_refills_the_same_file(library: SkillLibrary, tmp_path: Path) -> None:
    from maniskill.fill.fill_request import Kappa

    plain = fill(request_for_step(library, "Grasp", "widget"), library, OfflineAgent(), tmp_path)
    given = fill(
        request_for_step(library, "Grasp", "widget", kappa=Kappa(shape="cone")),
        library,
        OfflineAgent(),
        tmp_path,
    )
    assert (plain.path, given.cache) == (given.path, "miss")
    assert given.document["provenance"]["kappa_source"] == "given"


def test_an_invalid_agent_answer_is_refused_and_nothing_is_written(
    library: SkillLibrary, tmp_path: Path
) -> None:
    request = request_for_step(library, "Grasp", "cup")
    with pytest.raises(FillError) as caught:
        fill(request, library, CountingAgent(corrupt=True), tmp_path)
    assert str(caught.value) == (
        "offline agent's contract for Grasp is invalid: normal.constraint: 'diagonal' is not "
        "one of ['upright', 'horizontal']"
    )
    assert not (tmp_path / "Grasp").exists()


def test_a_hand_edited_bad_artifact_is_rejected_on_load(
    library: SkillLibrary, tmp_path: Path
) -> None:
    result = fill(request_for_step(library, "Grasp", "cup"), library, OfflineAgent(), tmp_path)
    document = yaml.safe_load(result.path.read_text())
    document["spec"]["template"]["stages"]["grasp"]["tolerance"] = "sloppy"
    del document["provenance"]["prompt_hash"]
    result.path.write_text(yaml.safe_dump(document))
    with pytest.raises(InvalidArtifact) as caught:
        load_filled(result.path, filled_skill_schema(library))
    assert caught.value.errors == [
        "provenance: 'prompt_hash' is a required property",
        "spec.template.stages.grasp.tolerance: 'precise' was expected",
    ]
    assert str(caught.value).startswith(f"{result.path}: not a valid FilledSkill:\n")
    # An invalid file in the way is committed work: refused, named with its fields, and left.
    edited = result.path.read_text()
    with pytest.raises(ArtifactInTheWay) as refused:
        fill(request_for_step(library, "Grasp", "cup"), library, OfflineAgent(), tmp_path)
    assert str(refused.value) == (
        f"{result.path}: not a valid FilledSkill:\n"
        "  provenance: 'prompt_hash' is a required property\n"
        "  spec.template.stages.grasp.tolerance: 'precise' was expected\n"
        f"{result.path} was not overwritten: fix it, or fill it again with msf fill --refill"
    )
    assert result.path.read_text() == edited
    # Asked for, a refill overwrites it.
    again = fill(request_for_step(library, "Grasp", "cup"), library, OfflineAgent(), tmp_path,
                 refill=True)
    assert (again.cache, again.path.read_text()) == ("miss", result.path.read_text())
    load_filled(again.path, filled_skill_schema(library))


def test_a_file_that_is_not_yaml_is_refused_too(library: SkillLibrary, tmp_path: Path) -> None:
    result = fill(request_for_step(library, "Grasp", "cup"), library, OfflineAgent(), tmp_path)
    result.path.write_bytes(b"apiVersion: \xff\n")
    with pytest.raises(ArtifactInTheWay) as refused:
        fill(request_for_step(library, "Grasp", "cup"), library, OfflineAgent(), tmp_path)
    assert str(refused.value) == (
        f"{result.path}: invalid UTF-8 byte 0xff at line 1, column 13; YAML files must be "
        f"UTF-8\n{result.path} was not overwritten: fix it, or fill it again with msf fill "
        "--refill"
    )


def test_refill_fills_again_even_a_valid_artifact(library: SkillLibrary, tmp_path: Path) -> None:
    request = request_for_step(library, "Grasp", "cup")
    first = fill(request, library, OfflineAgent(), tmp_path)
    agent = CountingAgent()
    again = fill(request, library, agent, tmp_path, refill=True)
    assert (again.cache, agent.calls) == ("miss", 2)
    assert again.path.read_text() == first.path.read_text()


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (
            {"skill": "Grasp", "obj": "cup", "meta": "Pik"},
            "unknown meta skill 'Pik' (did you mean 'Pick'?); known: Fold, Pick, Place, Pour, "
            "PutDown, Stack, Unscrew",
        ),
        (
            {"skill": "Release", "obj": "cup", "meta": "Pick"},
            "Pick has no Release step; its steps: Grasp, MoveTo",
        ),
        (
            {"skill": "Grasp", "obj": "cup", "meta": "Pick", "index": 5},
            "Pick has steps 0..1; got 5",
        ),
        (
            {"skill": "Grasp", "obj": "cup", "meta": "Pick", "index": 1},
            "step 1 of Pick is MoveTo, not Grasp",
        ),
    ],
)
def test_bad_requests_name_the_problem(
    library: SkillLibrary, kwargs: dict[str, Any], message: str
) -> None:
    with pytest.raises(FillError) as caught:
        request_for_step(library, **kwargs)
    assert str(caught.value) == message


def test_unknown_mode_and_ablation(library: SkillLibrary, tmp_path: Path) -> None:
    with pytest.raises(FillError) as caught:
        fill(FillRequest("Rotate", "jar", mode="spin"), library, OfflineAgent(), tmp_path)
    assert str(caught.value) == "Rotate has no mode 'spin'; its modes: tilt, turn"
    with pytest.raises(FillError) as caught:
        FillRequest("Grasp", "jar", ablation="a3")
    assert str(caught.value) == "unknown ablation 'a3'; known: none, a1, a2"
