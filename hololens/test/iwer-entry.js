// Tests only: Meta's WebXR emulator (iwer) as an immersive-ar runtime in headless Chromium,
// injected before the page loads (never part of the shipped bundle).
import { XRDevice, metaQuest3 } from "iwer";

const device = new XRDevice(metaQuest3);
device.installRuntime({ forceInstall: true });
window.labkitIWER = device;
