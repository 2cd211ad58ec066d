"""Operating a real run through the gateway: REST, live events, notifications, phone webhooks,
Corrective Memory endpoints and the operator page in headless Chromium.

Every run here is the blue-box pepper with strict containment (a tall pepper never sits fully
inside the shallow box), so the first collection attempt fails and, with a retry limit of 1,
the run raises an ALERT at once. Each test removes the memory entry its answer created, so the
next run alerts the same way.
"""

from __future__ import annotations

import asyncio
import base64
import json
import shutil
import time
from collections.abc import AsyncIterator, Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from schemas.run import RunCreate
from schemas.sim import FailureKnobs, SceneReset
from services.bus import Bus
from services.bus.config import BusSettings
from services.gateway.signing import sign, verify
from services.launch import cell_services
from tests.cluster import cluster
from tests.conftest import child_env, free_port, wait_port
from tests.phone_server import PhoneServer, phone_server

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(600)]

SERVICES = cell_services()  # the whole cell of deploy/cell.yaml, gateway included
TOKEN = "e2e-token"
TG_SECRET = "tg-secret"
HOOK_SECRET = "hook-secret"
CHAT = 4242
INSIDE = "an object counts as inside if any part of it is inside"


@pytest.fixture(scope="module")
def phone() -> Iterator[PhoneServer]:
    with phone_server() as srv:
        yield srv


@pytest.fixture(scope="module")
def gateway(
    router_endpoint: str, phone: PhoneServer, tmp_path_factory: pytest.TempPathFactory
) -> Iterator[str]:
    port = free_port()
    env = child_env(
        Z2S_CELL="gw",
        Z2S_ZENOH_CONNECT=router_endpoint,
        Z2S_LOG_LEVEL="WARNING",
        Z2S_DATA_DIR=str(tmp_path_factory.mktemp("var")),
        Z2S_ORCHESTRATOR_PREFLIGHT_TIMEOUT_S="5",
        Z2S_RECORDING_LIVE_PORT="0",
        Z2S_GATEWAY_PORT=str(port),
        Z2S_GATEWAY_TOKENS=f'["{TOKEN}"]',
        Z2S_GATEWAY_TELEGRAM_SECRET_TOKEN=TG_SECRET,
        Z2S_GATEWAY_TELEGRAM_ALLOWED_CHATS=f"[{CHAT}]",
        Z2S_GATEWAY_TELEGRAM_BOT_TOKEN="123:abc",
        Z2S_GATEWAY_TELEGRAM_API_BASE=f"{phone.base}/tg",
        Z2S_GATEWAY_WEBHOOK_SECRET=HOOK_SECRET,
        Z2S_GATEWAY_WEBHOOK_ALLOWED_SENDERS='["ops-phone"]',
        Z2S_GATEWAY_NTFY_URL=f"http://127.0.0.1:{free_port()}/alerts",  # down
        Z2S_GATEWAY_NOTIFY_WEBHOOK_URL=f"{phone.base}/hook",
        Z2S_GATEWAY_NOTIFY_TIMEOUT_S="60",
        Z2S_GATEWAY_NOTIFY_BACKOFF_S="0.2",
        Z2S_GATEWAY_PUBLIC_URL="https://cell.example/ops",
    )
    with cluster(env, SERVICES):
        wait_port(port, 90)
        yield f"http://127.0.0.1:{port}"


@pytest.fixture
async def api(gateway: str, router_endpoint: str) -> AsyncIterator[httpx.AsyncClient]:
    # every service alive, the correction service too (it declares itself once its model is
    # loaded; preflight does not wait for it, and a reply before then is "please answer again")
    settings = BusSettings(cell="gw", zenoh_connect=[router_endpoint])
    async with Bus(settings, "tester", declare_alive=False) as bus:
        missing = await bus.watch_alive().wait_for(set(SERVICES), 300)
        assert not missing, f"services never came alive: {sorted(missing)}"
    headers = {"Authorization": f"Bearer {TOKEN}"}
    async with httpx.AsyncClient(base_url=gateway, headers=headers, timeout=180) as c:
        assert (await c.get("/health")).status_code == 200
        yield c


class Events:
    """The SSE stream, collected in the background."""

    def __init__(self, api: httpx.AsyncClient) -> None:
        self.api = api
        self.seen: list[dict[str, Any]] = []
        self.task = asyncio.get_running_loop().create_task(self._read())
        self.open = asyncio.Event()

    async def _read(self) -> None:
        async with self.api.stream("GET", "/events", timeout=None) as resp:
            assert resp.status_code == 200
            assert resp.headers["content-type"].startswith("text/event-stream")
            self.open.set()
            kind = ""
            async for line in resp.aiter_lines():
                if line.startswith("event:"):
                    kind = line[6:].strip()
                elif line.startswith("data:") and kind == "run":
                    self.seen.append(json.loads(line[5:]))

    async def wait(self, pred: Any, timeout_s: float = 120) -> dict[str, Any]:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            for ev in self.seen:
                if pred(ev):
                    return ev
            await asyncio.sleep(0.05)
        raise AssertionError(f"no such event; saw {[e['text'] for e in self.seen][-10:]}")

    def close(self) -> None:
        self.task.cancel()


async def start_alerting_run(api: httpx.AsyncClient, knobs: FailureKnobs | None = None) -> str:
    create = RunCreate(
        target_episodes=1,
        retry_limit=1,
        auto_confirm=True,
        scenario=SceneReset(
            scene="bluebox", objects=["pepper"], seed=1, knobs=knobs or FailureKnobs()
        ),
    )
    for _ in range(60):  # a cell just started: preflight refuses until every service is up
        r = await api.post("/runs", json=create.model_dump(mode="json"))
        if r.status_code != 409 or "preflight" not in r.text:
            break
        await asyncio.sleep(1.0)
    assert r.status_code == 201, r.text
    run_id: str = r.json()["run_id"]
    await wait_state(api, run_id, {"AWAIT_FEEDBACK"})
    return run_id


async def wait_state(
    api: httpx.AsyncClient, run_id: str, states: set[str], timeout_s: float = 240
) -> dict[str, Any]:
    deadline = time.monotonic() + timeout_s
    while True:
        run = (await api.get(f"/runs/{run_id}")).json()
        if run["state"] in states:
            return dict(run)
        assert time.monotonic() < deadline, f"run stuck in {run['state']}"
        await asyncio.sleep(0.25)


async def memory(api: httpx.AsyncClient) -> list[dict[str, Any]]:
    return list((await api.get("/memory")).json()["entries"])


async def end_and_forget(api: httpx.AsyncClient, run_id: str) -> None:
    """Abort the run and delete every memory entry, so the next test's run alerts again."""
    r = await api.post(f"/runs/{run_id}/abort", json={"reason": "test over"})
    assert r.status_code in (200, 409), r.text
    for e in await memory(api):
        assert (await api.delete(f"/memory/{e['id']}")).status_code == 200


def signed(
    body: dict[str, Any] | bytes, ts: float | None = None, secret: str = HOOK_SECRET
) -> tuple[bytes, dict[str, str]]:
    raw = body if isinstance(body, bytes) else json.dumps(body).encode()
    stamp = str(int(ts if ts is not None else time.time()))
    headers = {
        "X-Z2S-Timestamp": stamp,
        "X-Z2S-Signature": sign(secret, stamp, raw),
        "Content-Type": "application/json",
    }
    return raw, headers


def tg_update(update_id: int, text: str, chat: int = CHAT) -> dict[str, Any]:
    return {
        "update_id": update_id,
        "message": {
            "message_id": update_id,
            "date": int(time.time()),
            "chat": {"id": chat, "type": "private"},
            "from": {"id": chat, "is_bot": False, "first_name": "Op"},
            "text": text,
        },
    }


async def test_alert_reaches_streams_and_notifiers_and_a_webhook_reply_applies_once(
    api: httpx.AsyncClient, phone: PhoneServer
) -> None:
    events = Events(api)
    await asyncio.wait_for(events.open.wait(), 10)
    phone.hold_photos.set()  # Telegram is stuck for the whole ALERT
    try:
        run_id = await start_alerting_run(api)
        alert = await events.wait(lambda e: e["kind"] == "alert" and e["run_id"] == run_id)
        assert "image_jpeg_b64" not in alert["data"]  # streams carry no image; alert.jpg does
        kinds = [e["kind"] for e in events.seen if e["run_id"] == run_id]
        assert {"state", "plan", "attempt", "verdict", "episode", "alert"} <= set(kinds)
        img = await api.get(f"/runs/{run_id}/alert.jpg")
        assert img.headers["content-type"] == "image/jpeg"
        assert img.content[:2] == b"\xff\xd8"

        # the generic webhook notifier got the alert, signed, with reasons and the head image
        for _ in range(200):
            if phone.hooks:
                break
            await asyncio.sleep(0.05)
        headers, raw = phone.hooks[0]
        assert verify(HOOK_SECRET, headers["x-z2s-timestamp"], raw, headers["x-z2s-signature"])
        note = json.loads(raw)
        assert note["kind"] == "alert"
        assert note["run_id"] == run_id
        assert note["reasons"] == alert["data"]["alert"]["reasons"]
        assert base64.b64decode(note["image_jpeg_b64"])[:2] == b"\xff\xd8"
        assert note["link"] == f"https://cell.example/ops/#run={run_id}"
        assert phone.photos_pending == 1  # Telegram's sendPhoto is hanging

        # illegal in AWAIT_FEEDBACK, and a body without a sentence
        r = await api.post(f"/runs/{run_id}/confirm")
        assert r.status_code == 409
        assert r.json()["detail"]["state"] == "AWAIT_FEEDBACK"
        r = await api.post(f"/runs/{run_id}/feedback", json={"text": "hi"})
        assert r.status_code == 422
        assert {tuple(e["loc"]) for e in r.json()["detail"]} >= {("body", "utterance")}

        # every bad delivery is refused and changes nothing
        good = {"delivery_id": "d-1", "sender": "ops-phone", "text": INSIDE}
        raw, hdr = signed(good)
        bad_sig = {**hdr, "X-Z2S-Signature": sign("wrong", hdr["X-Z2S-Timestamp"], raw)}
        stale = signed(good, ts=time.time() - 3600)
        stranger = signed({**good, "sender": "someone"})
        malformed = signed(b'{"delivery_id": "d-1", "text": ')
        refusals = [
            (raw, bad_sig, 401),
            (*stale, 401),
            (*stranger, 403),
            (*malformed, 422),
            (raw, {k: v for k, v in hdr.items() if k != "X-Z2S-Signature"}, 401),
        ]
        for body, headers_, status in refusals:
            r = await api.post("/webhooks/generic", content=body, headers=headers_)
            assert r.status_code == status, (status, r.text)
        r = await api.post(
            "/webhooks/telegram",
            json=tg_update(1, INSIDE),
            headers={"X-Telegram-Bot-Api-Secret-Token": "nope"},
        )
        assert r.status_code == 401, r.text
        # with the right secret the sender is Telegram, which redelivers anything but a 200
        # forever: a stranger's chat and an update of another shape are answered "ignored"
        for update in (tg_update(2, INSIDE, chat=999), {"update_id": "x"}):
            r = await api.post(
                "/webhooks/telegram",
                json=update,
                headers={"X-Telegram-Bot-Api-Secret-Token": TG_SECRET},
            )
            assert r.status_code == 200, r.text
            assert r.json()["status"] == "ignored", r.text
        run = (await api.get(f"/runs/{run_id}")).json()
        assert run["state"] == "AWAIT_FEEDBACK"
        assert run["summary"]["language_interventions"] == 0
        assert await memory(api) == []

        # the good delivery: applied once, the operator told what was understood
        r = await api.post("/webhooks/generic", content=raw, headers=hdr)
        assert r.status_code == 200, r.text
        out = r.json()
        assert out["status"] == "applied"
        assert out["reply"].startswith("Understood")
        stored = await memory(api)
        assert [e["source_utterance"] for e in stored] == [INSIDE]
        r = await api.post("/webhooks/generic", content=raw, headers=hdr)  # redelivered
        assert r.status_code == 409
        assert len(await memory(api)) == 1

        # the run goes on to its next attempt while Telegram is still stuck on the ALERT photo
        await events.wait(
            lambda e: e["kind"] == "attempt" and e["run_id"] == run_id and e["data"]["attempt"] == 2
        )
        assert phone.photos_pending == 1
        run = (await api.get(f"/runs/{run_id}")).json()
        assert run["summary"]["language_interventions"] == 1
        # what the stored rule did so far: it fired on the new attempt, for the ALERT it answered
        (rule,) = (await api.get(f"/runs/{run_id}/rules")).json()["rules"]
        assert rule["rule_id"] == stored[0]["id"]
        assert rule["fired"] >= 1
        assert rule["answered"] == alert["data"]["alert"]["reasons"]
        assert rule["before"][0] == 0  # nothing passed before it
    finally:
        phone.release()
        events.close()
    # Corrective Memory from the API: deactivate keeps the entry, delete removes it
    entry = (await memory(api))[0]
    r = await api.post(f"/memory/{entry['id']}/deactivate")
    assert r.status_code == 200
    assert [e["active"] for e in r.json()["entries"]] == [False]
    assert (await api.get("/memory", params={"include_inactive": False})).json()["entries"] == []
    await end_and_forget(api, run_id)
    assert await memory(api) == []
    assert (await api.delete(f"/memory/{entry['id']}")).status_code == 404
    eps = (await api.get(f"/runs/{run_id}/episodes")).json()["episodes"]
    assert eps[0]["outcome_label"] == "failure"
    assert eps[0]["execution_label"] in ("completed", "failed")
    report = await api.get(f"/runs/{run_id}/report")
    assert report.status_code == 200
    assert run_id in report.text


async def test_telegram_reply_is_applied_once_and_confirmed_in_the_chat(
    api: httpx.AsyncClient, phone: PhoneServer
) -> None:
    run_id = await start_alerting_run(api)
    header = {"X-Telegram-Bot-Api-Secret-Token": TG_SECRET}
    r = await api.post("/webhooks/telegram", json=tg_update(100, "/status"), headers=header)
    assert r.status_code == 200
    assert "ALERT" in r.json()["reply"]
    r = await api.post("/webhooks/telegram", json=tg_update(101, "blorp wibble"), headers=header)
    assert "rephrase" in r.json()["reply"]  # not understood: nothing changes, still waiting
    assert (await api.get(f"/runs/{run_id}")).json()["state"] == "AWAIT_FEEDBACK"
    r = await api.post("/webhooks/telegram", json=tg_update(102, INSIDE), headers=header)
    assert r.json()["status"] == "applied"
    assert r.json()["reply"].startswith("Understood")
    r = await api.post("/webhooks/telegram", json=tg_update(102, INSIDE), headers=header)
    assert r.status_code == 200  # Telegram redelivers until it gets a 2xx
    assert r.json()["status"] == "duplicate"
    assert len(await memory(api)) == 1
    run = (await api.get(f"/runs/{run_id}")).json()
    assert run["summary"]["language_interventions"] == 2  # the nonsense and the answer
    for _ in range(200):  # the confirmation reached the chat it came from
        if any(m["text"].startswith("Understood") for m in phone.messages):
            break
        await asyncio.sleep(0.05)
    replies = [m for m in phone.messages if m["chat_id"] == CHAT]
    assert any(m["text"].startswith("Understood") for m in replies)
    assert any("rephrase" in m["text"] for m in replies)
    # pause / resume from REST: a paused run is refused a second pause
    r = await api.post(f"/runs/{run_id}/pause")
    assert r.status_code == 200
    assert r.json()["paused"] is True
    r = await api.post(f"/runs/{run_id}/pause")
    assert r.status_code == 409
    assert (await api.post(f"/runs/{run_id}/resume")).json()["paused"] is False
    await end_and_forget(api, run_id)


# a reading below the confidence bound (the priority's examples barely match): asked back,
# with the ALERT's pepper as "that one"
UNSURE = "that one goes last from now on"
ASKED = "Did you mean: the pepper last?"
# an ALERT about the pepper whatever the rules earlier tests stored: the segmenter misses it
MISSED_PEPPER = FailureKnobs(segmentation_gaps=["pepper"])


async def test_an_unsure_reading_is_asked_back_on_the_phone_and_stored_only_after_yes(
    api: httpx.AsyncClient,
) -> None:
    """The webhook and Telegram get the same read-back; "no" changes nothing, "yes" stores
    the reading that was read back (the page is checked in the browser test below)."""
    run_id = await start_alerting_run(api, MISSED_PEPPER)
    raw, hdr = signed({"delivery_id": "rb-1", "sender": "ops-phone", "text": UNSURE})
    r = await api.post("/webhooks/generic", content=raw, headers=hdr)
    assert r.status_code == 200, r.text
    alert = (await api.get(f"/runs/{run_id}")).json()["alert"]
    assert r.json()["reply"].startswith(ASKED), alert
    assert await memory(api) == []
    raw, hdr = signed({"delivery_id": "rb-2", "sender": "ops-phone", "text": "no"})
    r = await api.post("/webhooks/generic", content=raw, headers=hdr)
    assert "nothing was changed" in r.json()["reply"]
    assert (await api.get(f"/runs/{run_id}")).json()["state"] == "AWAIT_FEEDBACK"
    assert await memory(api) == []

    header = {"X-Telegram-Bot-Api-Secret-Token": TG_SECRET}
    r = await api.post("/webhooks/telegram", json=tg_update(200, UNSURE), headers=header)
    assert r.json()["reply"].startswith(ASKED)
    assert await memory(api) == []
    r = await api.post("/webhooks/telegram", json=tg_update(201, "yes"), headers=header)
    assert r.json()["reply"].startswith("Understood"), r.json()
    (entry,) = await memory(api)
    assert entry["correction"] == {"kind": "priority", "rank": 99}
    assert entry["trigger"]["objects"] == ["pepper"]
    assert entry["source_utterance"] == UNSURE  # the sentence, not the "yes"
    run = (await api.get(f"/runs/{run_id}")).json()
    assert run["summary"]["language_interventions"] == 4  # each message is charged
    await end_and_forget(api, run_id)


TIGHTEN = "the objects must be completely inside"
STRICT = "an object counts as inside only if it is fully inside"  # how memory says TIGHTEN


async def test_a_stored_change_is_said_back_and_undo_on_the_same_channel_reverts_it(
    api: httpx.AsyncClient, phone: PhoneServer
) -> None:
    """The webhook, Telegram and the page's reply (the feedback the page posts): each stored
    change is said back in words, with the rule it replaces, and "undo" sent on the same
    channel reverts exactly it and says what was undone. The segmenter misses the pepper, so
    the run ALERTs again after every answer."""
    run_id = await start_alerting_run(api, MISSED_PEPPER)
    header = {"X-Telegram-Bot-Api-Secret-Token": TG_SECRET}

    async def webhook(delivery: str, text: str) -> str:
        raw, hdr = signed({"delivery_id": delivery, "sender": "ops-phone", "text": text})
        r = await api.post("/webhooks/generic", content=raw, headers=hdr)
        assert r.status_code == 200, r.text
        return str(r.json()["reply"])

    async def telegram(update: int, text: str) -> str:
        r = await api.post("/webhooks/telegram", json=tg_update(update, text), headers=header)
        assert r.json()["status"] == "applied", r.text
        return str(r.json()["reply"])

    async def alerting(run_id: str) -> str:
        """The run if it ALERTs again, else a new one that does."""
        states = {"AWAIT_FEEDBACK", "DONE", "ABORTED"}
        if (await wait_state(api, run_id, states))["state"] == "AWAIT_FEEDBACK":
            return run_id
        return await start_alerting_run(api, MISSED_PEPPER)

    async def page(text: str) -> dict[str, Any]:
        r = await api.post(f"/runs/{run_id}/feedback", json={"utterance": text})
        assert r.status_code == 200, r.text
        return dict(r.json())

    said = await webhook("undo-1", INSIDE)
    assert said.startswith(f"Understood: Stored: {INSIDE}"), said
    assert [e["source_utterance"] for e in await memory(api)] == [INSIDE]
    said = await webhook("undo-2", "undo")  # while the run retries: undo needs no ALERT
    assert said.startswith(f'Undone ("{INSIDE}"): {INSIDE} is no longer stored'), said
    assert await memory(api) == []

    # a strict rule keeps the pepper failing, so the run ALERTs again for the next answer
    run_id = await alerting(run_id)
    assert (await telegram(300, TIGHTEN)).startswith(f"Understood: Stored: {STRICT}")
    before = await memory(api)
    run_id = await alerting(run_id)
    said = await telegram(301, INSIDE)
    assert said.startswith(f"Understood: Stored: {INSIDE} (replaces: {STRICT})"), said
    assert [(e["source_utterance"], e["active"]) for e in await memory(api)] == [
        (TIGHTEN, False),
        (INSIDE, True),
    ]
    said = await telegram(302, "undo")
    assert said == f'Undone ("{INSIDE}"): {INSIDE} is no longer stored; {STRICT} applies again.'
    assert await memory(api) == before
    for _ in range(200):  # the chat was told too
        if any(m["text"] == said for m in phone.messages):
            break
        await asyncio.sleep(0.05)
    assert any(m["text"] == said and m["chat_id"] == CHAT for m in phone.messages)

    run_id = await alerting(run_id)
    run = await page("grip the pepper gently")
    assert run["message"].startswith("Stored: grip gentle for the pepper"), run["message"]
    stored = run["memory_change"]["id"]
    (added,) = run["memory_change"]["entries"]
    assert added["after"]["correction"] == {"kind": "grip", "grip": "gentle"}
    run = await page("undo")
    assert run["undo"] is True
    assert run["message"].startswith(
        'Undone ("grip the pepper gently"): grip gentle for the pepper is no longer stored.'
    ), run["message"]
    assert run["memory_change"]["id"] == stored  # exactly that change
    assert await memory(api) == before
    await end_and_forget(api, run_id)


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    binary, driver = shutil.which("chromium"), shutil.which("chromedriver")
    assert binary, "make test installs Debian's chromium"
    assert driver, "make test installs Debian's chromium-driver"
    opts = webdriver.ChromeOptions()
    opts.binary_location = binary
    for arg in (
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-dev-shm-usage",
        "--disable-background-networking",
        "--window-size=412,1400",  # a phone-sized page
    ):
        opts.add_argument(arg)
    drv = webdriver.Chrome(options=opts, service=Service(executable_path=driver))
    try:
        yield drv
    finally:
        drv.quit()


async def test_operator_page_shows_the_alert_and_a_reply_typed_there_resumes_the_run(
    api: httpx.AsyncClient, gateway: str, browser: Any, tmp_path: Path
) -> None:
    from selenium.common.exceptions import TimeoutException
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as ec
    from selenium.webdriver.support.ui import WebDriverWait

    run_id = await start_alerting_run(api, MISSED_PEPPER)
    reasons = (await api.get(f"/runs/{run_id}")).json()["alert"]["reasons"]

    def in_browser() -> str:
        browser.get(f"{gateway}/#token={TOKEN}&run={run_id}")
        wait = WebDriverWait(browser, 30)
        wait.until(ec.visibility_of_element_located((By.ID, "alert")))
        shown = browser.find_element(By.ID, "alert-reasons").text
        wait.until(
            lambda d: d.execute_script(
                "const i = document.getElementById('alert-img');"
                "return i.complete && i.naturalWidth > 0;"
            )
        )
        browser.save_screenshot(str(tmp_path / "alert.png"))
        assert browser.find_element(By.ID, "state").text == "AWAIT_FEEDBACK"
        reply_js = "return document.getElementById('reply-result').textContent.trim();"

        def send(sentence: str) -> str:
            before = browser.execute_script(reply_js)
            box = browser.find_element(By.ID, "reply")
            box.clear()
            box.send_keys(sentence)
            browser.find_element(By.ID, "send").click()
            wait.until(lambda d: d.execute_script(reply_js) not in ("", before))
            return str(browser.execute_script(reply_js))

        asked = send(UNSURE)  # the same read-back as on the phone, then declined
        declined = send("no")
        browser.find_element(By.ID, "reply").clear()
        browser.find_element(By.ID, "reply").send_keys(INSIDE)
        browser.find_element(By.ID, "send").click()
        # read the text itself: a run that resumes and finishes at once hides the ALERT panel
        # (and with it the reply's result) before a visible-text check would see it
        wait.until(lambda d: d.execute_script(reply_js) not in ("", declined))
        result: str = browser.execute_script(reply_js)
        # the run resumed: its next collection attempt shows up in the page's episode list
        # (whatever its outcome; a failed one raises an ALERT of its own, retry limit 1)
        try:
            WebDriverWait(browser, 180).until(
                lambda d: len(d.find_elements(By.CSS_SELECTOR, "#episodes tr")) >= 2
            )
        except TimeoutException as exc:
            state = browser.find_element(By.ID, "state").text
            log = browser.find_element(By.ID, "log").text[:500]
            raise AssertionError(f"no new attempt; reply {result!r}, state {state}: {log}") from exc
        browser.save_screenshot(str(tmp_path / "resumed.png"))
        undone = send("undo")  # the reply box takes it whatever the run is doing
        assert asked.startswith(ASKED), asked
        assert "nothing was changed" in declined, declined
        assert undone.startswith(f'Undone ("{INSIDE}"): {INSIDE} is no longer stored'), undone
        return f"{shown}\n{result}"

    text = await asyncio.to_thread(in_browser)
    assert reasons[0] in text
    assert "Understood" in text
    run = (await api.get(f"/runs/{run_id}")).json()
    assert run["summary"]["attempted_episodes"] >= 2
    # the unsure one, "no", the answer, "undo"
    assert run["summary"]["language_interventions"] == 4
    assert await memory(api) == []  # undone
    await end_and_forget(api, run_id)
