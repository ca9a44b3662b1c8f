"""The Anthropic agent (`--agent anthropic`): Claude through the Messages API.

One call for the contract agent and one for the skill agent, each forced to
answer through a tool whose input schema is that skill's part of the
FilledSkill JSON Schema (`SKILL.contract`, `SKILL.template`). The static
prefix (the agent's instructions) is marked for prompt caching. An answer that
does not validate is sent back with the validation errors, at most
`MAX_RETRIES` times, then it is a `FillError`. The answer is only ever parsed
as JSON data; nothing the model says is executed.

The API key is read from ANTHROPIC_API_KEY only, and is never logged, printed
or written. The current Messages API (version 2026-10-21, SDK 2.x) no longer
accepts sampling parameters, so no temperature is sent: repeatability comes
from the fixed prompt and the artifact cache, which never calls the model
twice for the same inputs.
"""

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import anthropic

from maniskill.artifacts.filled_skill import schema_errors
from maniskill.artifacts.filled_skill_schema import contract_schema, template_schema
from maniskill.artifacts.hashing import content_hash
from maniskill.artifacts.skill_library_document import atomic_skill_data, library_spec
from maniskill.exceptions import FillError
from maniskill.fill.agent import AgentAnswer
from maniskill.fill.fill_request import FillRequest
from maniskill.library import AtomicSkillDef, SkillLibrary

#: The model used unless `--model` or MSF_ANTHROPIC_MODEL says otherwise.
DEFAULT_MODEL = "claude-sonnet-5"

#: How often an invalid answer is sent back with its errors before giving up.
MAX_RETRIES = 2

MAX_TOKENS = 2048

PROMPTS = Path(__file__).resolve().parent / "prompts"


def _request_facts(request: FillRequest) -> dict[str, Any]:
    return {
        "object": request.object,
        "target": request.target,
        "mode": request.mode,
        "kappa": request.kappa.as_dict() if request.kappa else None,
        "meta_skill": request.meta,
        "index_in_meta_skill": request.index,
        "steps_after_this_one": list(request.downstream),
        # What those steps declare they need of this one (the skills' `need` declarations).
        "needs_of_later_steps": [
            f"{n.source()}: {n.why} Asks for: "
            + "; ".join([*([f"normal {n.normal_said()}"] if n.normal else []),
                         *(f"{label}: {text}" for label, text in n.keypoints)])
            for n in request.needs
        ],
        "hints": list(request.hints),
    }


def _skill_facts(skill: AtomicSkillDef) -> dict[str, Any]:
    return {"skill": skill.name, **atomic_skill_data(skill)}


@dataclass
class AnthropicAgent:
    """Claude as the paper's contract and skill agents."""

    model: str = field(default_factory=lambda: os.environ.get("MSF_ANTHROPIC_MODEL", DEFAULT_MODEL))
    http_client: Any = None  # an httpx client, for tests through a fake transport
    max_api_retries: int = 2
    name: str = "anthropic"
    _client: Any = field(default=None, init=False, repr=False)

    def _messages(self) -> Any:
        if self._client is None:
            key = os.environ.get("ANTHROPIC_API_KEY")
            if not key:
                raise FillError(
                    "--agent anthropic needs an API key in the ANTHROPIC_API_KEY environment "
                    "variable; the offline agent (the default) needs none"
                )
            self._client = anthropic.Anthropic(
                api_key=key, http_client=self.http_client, max_retries=self.max_api_retries
            )
        return self._client.messages

    @staticmethod
    def _system(kind: str) -> list[dict[str, Any]]:
        text = (PROMPTS / f"{kind}_agent.md").read_text(encoding="utf-8")
        return [{"type": "text", "text": text, "cache_control": {"type": "ephemeral"}}]

    def _contract_prompt(self, skill: AtomicSkillDef, request: FillRequest) -> str:
        return json.dumps(
            {"skill_schema": _skill_facts(skill), "request": _request_facts(request)},
            indent=1,
            sort_keys=True,
        )

    def prompt_digest(self, skill: AtomicSkillDef, request: FillRequest) -> str:
        """A hash of the model, both instructions and the contract agent's prompt."""
        return content_hash(
            {
                "model": self.model,
                "contract_system": self._system("contract")[0]["text"],
                "skill_system": self._system("skill")[0]["text"],
                "prompt": self._contract_prompt(skill, request),
                "tools": [contract_schema(skill)],
            }
        )

    def fill_contract(self, skill: AtomicSkillDef, request: FillRequest) -> AgentAnswer:
        """Asks Claude for the filled contract."""
        answer = self._ask(
            "contract",
            "submit_contract",
            contract_schema(skill),
            self._contract_prompt(skill, request),
        )
        source = "given" if request.kappa else "model"
        return AgentAnswer(answer.data, answer.tokens, answer.notes, {"kappa_source": source})

    def fill_skill(
        self,
        skill: AtomicSkillDef,
        contract: dict[str, Any],
        request: FillRequest,
        library: SkillLibrary,
    ) -> AgentAnswer:
        """Asks Claude for the filled template, showing it the filled contract."""
        classes = library_spec(library)
        prompt = json.dumps(
            {
                "skill_schema": _skill_facts(skill),
                "filled_contract": contract,
                "offset_classes": classes["offset_classes"],
                "tolerance_classes": classes["tolerance_classes"],
                "request": _request_facts(request),
            },
            indent=1,
            sort_keys=True,
        )
        return self._ask("skill", "submit_template", template_schema(skill, library), prompt)

    def _ask(self, kind: str, tool: str, schema: dict[str, Any], prompt: str) -> AgentAnswer:
        messages: list[dict[str, Any]] = [{"role": "user", "content": prompt}]
        tokens = 0
        notes: list[str] = []
        for attempt in range(MAX_RETRIES + 1):
            response = self._call(kind, tool, schema, messages)
            usage = response.usage
            tokens += int(usage.input_tokens or 0) + int(usage.output_tokens or 0)
            if response.stop_reason == "refusal":
                raise FillError(f"the {kind} agent ({self.model}) refused to answer")
            use = next(
                (b for b in response.content if b.type == "tool_use" and b.name == tool), None
            )
            if use is None:
                problem = (
                    "the answer was cut off (max_tokens)"
                    if response.stop_reason == "max_tokens"
                    else f"the answer did not call {tool}"
                )
                errors = [problem]
                reply: list[dict[str, Any]] = [
                    {"type": "text", "text": f"{problem}. Answer by calling {tool}."}
                ]
            else:
                answer = use.input if isinstance(use.input, dict) else {}
                errors = schema_errors(answer, schema)
                if not errors:
                    if attempt:
                        notes.append(f"{kind} agent answered validly after {attempt} retries")
                    return AgentAnswer(answer, tokens=tokens, notes=tuple(notes))
                reply = [
                    {
                        "type": "tool_result",
                        "tool_use_id": use.id,
                        "is_error": True,
                        "content": "The input does not match the schema:\n" + "\n".join(errors),
                    }
                ]
            messages.append(
                {
                    "role": "assistant",
                    "content": [b.model_dump(exclude_none=True) for b in response.content],
                }
            )
            messages.append({"role": "user", "content": reply})
            notes.append(f"{kind} agent attempt {attempt + 1} rejected: {'; '.join(errors)}")
        raise FillError(
            f"the {kind} agent ({self.model}) gave no valid answer in {MAX_RETRIES + 1} tries; "
            f"last problems: {'; '.join(errors)}"
        )

    def _call(
        self, kind: str, tool: str, schema: dict[str, Any], messages: list[dict[str, Any]]
    ) -> Any:
        try:
            return self._messages().create(
                model=self.model,
                max_tokens=MAX_TOKENS,
                system=self._system(kind),
                tools=[
                    {
                        "name": tool,
                        "description": f"Submit the filled {kind} ({schema.get('title')}).",
                        "input_schema": schema,
                    }
                ],
                tool_choice={"type": "tool", "name": tool},
                messages=messages,
            )
        except anthropic.RateLimitError:
            raise FillError(
                f"the Anthropic API rate-limited the {kind} agent (HTTP 429) after "
                f"{self.max_api_retries} retries; try again later"
            ) from None
        except anthropic.APIStatusError as error:
            raise FillError(
                f"the Anthropic API refused the {kind} agent's request (HTTP "
                f"{error.status_code}): {error.message}"
            ) from None
        except anthropic.APIConnectionError:
            raise FillError(
                f"cannot reach the Anthropic API for the {kind} agent (a network problem)"
            ) from None
