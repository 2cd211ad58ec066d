"""The plug-in planner: any OpenAI-compatible LLM writes the plan from the instruction and the
observation, with the ``Plan`` JSON schema as its response format. The reply is validated by
pydantic and by the workspace guards; an invalid one is re-asked once, then the embedded plan
is used and the reason is kept, so a run never starts from an unvalidated plan.
"""

from __future__ import annotations

import json

from pydantic import ValidationError

from schemas.run import Plan
from schemas.workspace import GUARDS
from z2s.chat import ChatClient, ChatError
from z2s.embedded_planner import Observation, embedded_plan

__all__ = ["LLMPlanner", "PlanningError"]

SYSTEM = (
    "You plan autonomous demonstration collection for a dual-arm tabletop robot. From the "
    "operator's instruction and the observed scene, write one plan: the collection routine "
    "(pick-and-place tasks: text_prompt, arm, x_place_m, y_place_m in that arm's base frame, "
    "depth_offset_m), the collection success criterion, the reset routine and the reset "
    "criterion. Reply with JSON only, matching the schema."
)


class PlanningError(Exception):
    pass


def _guard_errors(plan: Plan) -> list[str]:
    out = []
    for name, tasks in (("collection", plan.collection), ("reset", plan.reset)):
        for i, t in enumerate(tasks):
            out += [
                f"{name}[{i}].{v}"
                for v in GUARDS.violations(t.x_place_m, t.y_place_m, t.depth_offset_m)
            ]
    return out


class LLMPlanner:
    def __init__(
        self, base_url: str, model: str, api_key: str | None = None, timeout_s: float = 60.0
    ) -> None:
        self.chat = ChatClient(base_url, model, api_key, timeout_s)

    async def plan(self, instruction: str, obs: Observation) -> tuple[Plan, str]:
        """(plan, note): the LLM's validated plan, or the embedded plan and why."""
        draft = embedded_plan(instruction, obs)  # the frame of reference the LLM may refine
        observation = {
            "scene": obs.scene,
            "objects": obs.objects,
            "object_xy_m": obs.positions,
            "containers_xy_m": obs.containers,
            "arm_bases": {a.value: T.tolist() for a, T in obs.T_world_base.items()},
            "example_plan": draft.model_dump(mode="json"),
        }
        messages = [
            {"role": "system", "content": SYSTEM},
            {
                "role": "user",
                "content": json.dumps({"instruction": instruction, "observation": observation}),
            },
        ]
        for attempt in range(2):
            try:
                text = await self.chat.complete(
                    messages,
                    response_format=ChatClient.json_schema_format("Plan", Plan.model_json_schema()),
                )
            except ChatError as exc:
                return draft, f"LLM planner failed ({exc}); using the embedded plan"
            try:
                plan = Plan.model_validate_json(text)
                problems = _guard_errors(plan)
                if not problems:
                    return plan, "plan written by the LLM planner"
                why = "; ".join(problems)
            except ValidationError as exc:
                why = f"{exc.errors()[0]['msg']} at {exc.errors()[0]['loc']}"
            if attempt == 0:
                messages += [
                    {"role": "assistant", "content": text},
                    {"role": "user", "content": f"Invalid plan: {why}. Reply again."},
                ]
        return draft, f"LLM plan invalid twice ({why}); using the embedded plan"

    async def aclose(self) -> None:
        await self.chat.aclose()
