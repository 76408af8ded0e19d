// The channel names the page uses, as labkit's server gives them (assets/labkit-channels.json,
// made from labkit's channel registry at run time): the page keeps no copy of them, so a
// renamed topic or a new way for a trial to end cannot leave it listening for nothing.

/** Where the server serves the names (labkit.live.transport.PAGE_CHANNELS_PATH). */
export const CHANNELS_URL = "assets/labkit-channels.json";

const TOPICS = ["scene", "tf", "events", "calibration", "rendered"];

/**
 * Check the server's answer: {scene, tf, events, calibration, rendered} topic names (strings
 * starting with "/") and trial_over, the /trial/events events that end a trial. Returns a
 * frozen copy; throws an Error saying what is wrong.
 */
export function parseChannels(value) {
  if (value === null || typeof value !== "object") throw new Error("channel names: expected a JSON object");
  const names = {};
  for (const key of TOPICS) {
    const topic = value[key];
    if (typeof topic !== "string" || !topic.startsWith("/")) {
      throw new Error(`channel names: ${key} must be a topic name starting with "/"; got ${JSON.stringify(topic)}`);
    }
    names[key] = topic;
  }
  const over = value.trial_over;
  if (!Array.isArray(over) || over.length === 0 || !over.every((e) => typeof e === "string")) {
    throw new Error(`channel names: trial_over must be a non-empty list of event names; got ${JSON.stringify(over)}`);
  }
  names.trialOver = Object.freeze([...over]);
  return Object.freeze(names);
}

/** Fetch and check the names (fetchImpl: window.fetch, or a stand-in in tests). */
export async function loadChannels(fetchImpl, url = CHANNELS_URL) {
  const response = await fetchImpl(url, { cache: "no-store" });
  if (!response.ok) throw new Error(`channel names: ${url} answered ${response.status}`);
  return parseChannels(await response.json());
}

/** Topics the page subscribes to. */
export const subscribedTopics = (names) => [names.scene, names.tf, names.events, names.calibration];

/** Client channels the page advertises (the only ones labkit lets a client publish on). */
export const publishedTopics = (names) => [names.rendered, names.calibration];
