// window.passidView: a read-only view of the page state for tests (getters over the store).
import { store } from './store.js';

export function installHook(scene) {
  const hook = {
    get connected() { return store.connected; },
    get hello() { return store.hello; },
    get model() { return store.model; },
    get poses() { return store.poses; },
    get lastPose() { return store.lastPose; },
    get rows() { return store.rows; },
    latestRow() { return store.rows.length ? store.rows[store.rows.length - 1] : null; },
    get events() { return store.events; },
    get params() { return store.params; },
    get verdicts() { return store.verdicts; },
    get replay() { return store.replay; },
    get resets() { return store.resets; },
    robotScreenBox() { return store.lastPose ? scene.robotScreenBox() : null; },
  };
  Object.defineProperty(window, 'passidView', { value: Object.freeze(hook), writable: false, configurable: false });
}
