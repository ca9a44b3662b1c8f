"""The Anthropic agent through the SDK's real HTTP layer, with a fake transport.

Every line of the agent and of the SDK runs; only the network is replaced by
an httpx MockTransport that answers like the Messages API does: tool_use
blocks with usage, malformed and truncated answers, refusals, rate limits.
"""

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx2
import pytest

from maniskill.artifacts.filled_skill_schema import contract_schema
from maniskill.dsl.loader import load_library
from maniskill.exceptions import FillError
from maniskill.fill.anthropic_agent import DEFAULT_MODEL, AnthropicAgent
from maniskill.fill.filler import fill, request_for_step
from maniskill.fill.offline_agent import OfflineAgent
from maniskill.library import SkillLibrary
from maniskill.resources import data_dir

API_KEY = "sk-ant-test-0123456789"

Reply = Callable[[dict[str, Any]], httpx2.Response]


@pytest.fixture(scope="module")
def library() -> SkillLibrary:
    return load_library([data_dir("skills"), data_dir("contracts")]).library


@pytest.fixture(autouse=True)
def api_key(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ANTHROPIC_API_KEY", API_KEY)
    monkeypatch.delenv("MSF_ANTHROPIC_MODEL", raising=False)


def message(content: list[dict[str, Any]], stop: str, body: dict[str, Any]) -> httpx2.Response:
    return httpx2.Response(
        200,
        json={
            "id": "msg_01XFDUDYJgAACzvnptvVoYEL",
            "type": "message",
            "role": "assistant",
            "model": body["model"],
            "content": content,
            "stop_reason": stop,
            "stop_sequence": None,
            "usage": {
                "input_tokens": 1480,
                "output_tokens": 212,
                "cache_creation_input_tokens": 0,
                "cache_read_input_tokens": 1024,
            },
        },
    )


def tool_answer(answer: dict[str, Any]) -> Reply:
    def reply(body: dict[str, Any]) -> httpx2.Response:
        tool = body["tools"][0]["name"]
        block = {
            "type": "tool_use",
            "id": "toolu_01A09q90qw90lq917835lq9",
            "name": tool,
            "input": answer,
        }
        return message([block], "tool_use", body)

    return reply


def truncated(body: dict[str, Any]) -> httpx2.Response:
    return message(
        [{"type": "text", "text": "Let me think about the cup's geome"}], "max_tokens", body
    )


def refusal(body: dict[str, Any]) -> httpx2.Response:
    return message([{"type": "text", "text": "I can't help with that."}], "refusal", body)


def rate_limited(body: dict[str, Any]) -> httpx2.Response:
    return httpx2.Response(
        429,
        headers={"retry-after-ms": "1", "request-id": "req_018EeWyXxfu5pfWkrYcMdjWG"},
        json={
            "type": "error",
            "error": {
                "type": "rate_limit_error",
                "message": "Number of request tokens has exceeded your per-minute rate limit",
            },
        },
    )


class FakeMessagesApi:
    """Answers POST /v1/messages from a script of replies, recording each request."""

    def __init__(self, replies: list[Reply]) -> None:
        self.replies = list(replies)
        self.requests: list[dict[str, Any]] = []
        self.headers: list[dict[str, str]] = []

    def __call__(self, request: httpx2.Request) -> httpx2.Response:
        assert request.url.path == "/v1/messages"
        body = json.loads(request.content)
        self.requests.append(body)
        self.headers.append(dict(request.headers))
        return self.replies.pop(0)(body)

    def agent(self, **kwargs: Any) -> AnthropicAgent:
        client = httpx2.Client(transport=httpx2.MockTransport(self))
        return AnthropicAgent(http_client=client, **kwargs)


def offline_answers(library: SkillLibrary, skill: str, **kwargs: Any) -> tuple[dict, dict]:
    """What a good model would answer: the offline agent's fill, as tool inputs."""
    request = request_for_step(library, skill, "black cup", **kwargs)
    agent = OfflineAgent()
    contract = agent.fill_contract(library.atomic[skill], request).data
    template = agent.fill_skill(library.atomic[skill], contract, request, library).data
    return contract, template


def test_fills_through_two_forced_tool_calls(library: SkillLibrary, tmp_path: Path) -> None:
    contract, template = offline_answers(library, "Grasp", meta="Pour")
    api = FakeMessagesApi([tool_answer(contract), tool_answer(template)])
    request = request_for_step(library, "Grasp", "black cup", meta="Pour")
    result = fill(request, library, api.agent(), tmp_path)
    assert result.cache == "miss"
    assert result.tokens == {"contract": 1692, "skill": 1692}
    assert result.document["spec"] == {"contract": contract, "template": template}
    provenance = result.document["provenance"]
    assert (provenance["agent"], provenance["model"]) == ("anthropic", DEFAULT_MODEL)
    assert provenance["kappa_source"] == "model"
    first, second = api.requests
    assert first["model"] == DEFAULT_MODEL
    assert first["tool_choice"] == {"type": "tool", "name": "submit_contract"}
    assert first["tools"][0]["input_schema"] == contract_schema(library.atomic["Grasp"])
    assert first["system"][0]["cache_control"] == {"type": "ephemeral"}
    assert "temperature" not in first
    prompt = json.loads(first["messages"][0]["content"])
    assert prompt["request"]["steps_after_this_one"] == [
        "MoveTo(held, @above target)",
        "Rotate(held, @tilt target)",
    ]
    (need,) = prompt["request"]["needs_of_later_steps"]
    assert need.startswith("Rotate.lip_pinch (rotate.skill:19): Rotate tilts the object next")
    assert need.endswith("Asks for: normal 25 .. 35 deg from world_z; grasp_left: the point "
                         "of the {object}'s rim farthest from the robot, on its outer face; "
                         "grasp_right: the point of the same rim section on the inner face, "
                         "opposite grasp_left")
    assert second["tool_choice"] == {"type": "tool", "name": "submit_template"}
    assert json.loads(second["messages"][0]["content"])["filled_contract"] == contract
    assert any(API_KEY in value for value in api.headers[0].values())
    assert API_KEY not in result.path.read_text()


def test_a_cache_hit_makes_no_request(library: SkillLibrary, tmp_path: Path) -> None:
    contract, template = offline_answers(library, "Grasp")
    api = FakeMessagesApi([tool_answer(contract), tool_answer(template)])
    request = request_for_step(library, "Grasp", "black cup")
    fill(request, library, api.agent(), tmp_path)
    again = fill(request, library, api.agent(), tmp_path)
    assert (again.cache, again.tokens, len(api.requests)) == ("hit", {"contract": 0, "skill": 0}, 2)


def test_a_malformed_answer_is_sent_back_with_its_errors(
    library: SkillLibrary, tmp_path: Path
) -> None:
    contract, template = offline_answers(library, "Grasp")
    bad = {**contract, "normal": {"constraint": "diagonal", "tolerance_deg": 20.0}}
    api = FakeMessagesApi([tool_answer(bad), tool_answer(contract), tool_answer(template)])
    result = fill(request_for_step(library, "Grasp", "black cup"), library, api.agent(), tmp_path)
    assert result.tokens == {"contract": 2 * 1692, "skill": 1692}
    retry = api.requests[1]["messages"]
    assert [m["role"] for m in retry] == ["user", "assistant", "user"]
    tool_result = retry[2]["content"][0]
    assert (tool_result["type"], tool_result["is_error"]) == ("tool_result", True)
    assert tool_result["tool_use_id"] == "toolu_01A09q90qw90lq917835lq9"
    assert (
        "normal.constraint: 'diagonal' is not one of ['upright', 'horizontal']"
        in (tool_result["content"])
    )
    assert (
        "contract agent answered validly after 1 retries" in result.document["provenance"]["notes"]
    )


def test_a_truncated_answer_is_asked_again(library: SkillLibrary, tmp_path: Path) -> None:
    contract, template = offline_answers(library, "Grasp")
    api = FakeMessagesApi([truncated, tool_answer(contract), tool_answer(template)])
    result = fill(request_for_step(library, "Grasp", "black cup"), library, api.agent(), tmp_path)
    assert result.cache == "miss"
    assert api.requests[1]["messages"][2]["content"][0]["text"] == (
        "the answer was cut off (max_tokens). Answer by calling submit_contract."
    )


def test_three_invalid_answers_are_a_clear_error(library: SkillLibrary, tmp_path: Path) -> None:
    api = FakeMessagesApi([tool_answer({"keypoints": {}})] * 3)
    with pytest.raises(FillError) as caught:
        fill(request_for_step(library, "Grasp", "black cup"), library, api.agent(), tmp_path)
    assert str(caught.value) == (
        f"the contract agent ({DEFAULT_MODEL}) gave no valid answer in 3 tries; last problems: "
        "<document>: 'normal' is a required property; keypoints: 'grasp_left' is a required "
        "property; keypoints: 'grasp_right' is a required property"
    )
    assert not (tmp_path / "Grasp").exists()


def test_a_refusal_is_a_clear_error(library: SkillLibrary, tmp_path: Path) -> None:
    api = FakeMessagesApi([refusal])
    with pytest.raises(FillError) as caught:
        fill(request_for_step(library, "Grasp", "black cup"), library, api.agent(), tmp_path)
    assert str(caught.value) == f"the contract agent ({DEFAULT_MODEL}) refused to answer"


def test_rate_limits_are_retried_then_reported(library: SkillLibrary, tmp_path: Path) -> None:
    contract, template = offline_answers(library, "Grasp")
    api = FakeMessagesApi([rate_limited, tool_answer(contract), tool_answer(template)])
    result = fill(
        request_for_step(library, "Grasp", "black cup"),
        library,
        api.agent(max_api_retries=1),
        tmp_path,
    )
    assert (result.cache, len(api.requests)) == ("miss", 3)
    exhausted = FakeMessagesApi([rate_limited, rate_limited])
    with pytest.raises(FillError) as caught:
        fill(
            request_for_step(library, "Grasp", "red cup"),
            library,
            exhausted.agent(max_api_retries=1),
            tmp_path,
        )
    assert str(caught.value) == (
        "the Anthropic API rate-limited the contract agent (HTTP 429) after 1 retries; "
        "try again later"
    )


def test_without_a_key_nothing_is_sent(
    library: SkillLibrary, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("ANTHROPIC_API_KEY")
    api = FakeMessagesApi([])
    with pytest.raises(FillError) as caught:
        fill(request_for_step(library, "Grasp", "black cup"), library, api.agent(), tmp_path)
    assert str(caught.value) == (
        "--agent anthropic needs an API key in the ANTHROPIC_API_KEY environment variable; "
        "the offline agent (the default) needs none"
    )
    assert api.requests == []


def test_the_model_is_configurable(
    library: SkillLibrary, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("MSF_ANTHROPIC_MODEL", "claude-opus-4-8")
    contract, template = offline_answers(library, "Release")
    api = FakeMessagesApi([tool_answer(contract), tool_answer(template)])
    result = fill(request_for_step(library, "Release", "black cup"), library, api.agent(), tmp_path)
    assert api.requests[0]["model"] == "claude-opus-4-8"
    assert result.document["provenance"]["model"] == "claude-opus-4-8"
