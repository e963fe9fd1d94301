"""A sweep as glTF (`slice --sweep A:B:N -o sweep.glb`) in the tools of the web: Khronos'
glTF validator (npm gltf-validator) reports no errors and no warnings, and three.js's GLTFLoader
(npm three), in headless Chromium, loads it and steps through its offsets: at each frame's time
exactly one node is shown, and it holds that offset's section.

usage: test_gltf.py HYPERSLICE WORKDIR   (exit 0: all held; 77: no chromium, node or npm
packages, skipped). HS_TEST_SEED sets the mesh's seed (default 1)."""
import functools
import http.server
import json
import os
import shutil
import sys
import threading

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import cdp  # noqa: E402
from checks import check, run, status  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
MODULES = os.path.join(HERE, "node_modules")


VALIDATE = """
const validator = require(process.argv[1] + '/gltf-validator');
const bytes = new Uint8Array(require('fs').readFileSync(process.argv[2]));
validator.validateBytes(bytes).then((r) => {
  console.log(JSON.stringify({errors: r.issues.numErrors, warnings: r.issues.numWarnings, infos: r.issues.numInfos,
                              messages: r.issues.messages.filter((m) => m.severity <= 1).slice(0, 5)}));
}, (e) => { console.log(JSON.stringify({failed: String(e)})); });
"""

PAGE = """<!doctype html><meta charset="utf-8"><title>glTF in three.js</title>
<script type="importmap">{"imports": {"three": "/node_modules/three/build/three.module.js",
                                      "three/addons/": "/node_modules/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { MeshoptDecoder } from "three/addons/libs/meshopt_decoder.module.js";
window.loaded = new GLTFLoader().setMeshoptDecoder(MeshoptDecoder).loadAsync("/sweep.glb").then((gltf) => {
  const frames = gltf.scene.children.filter((n) => n.isMesh || n.children.length);
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const clip = gltf.animations[0];
  mixer.clipAction(clip).play();
  const triangles = (node) => { let n = 0; node.traverse((o) => { if (o.isMesh) n += (o.geometry.index ? o.geometry.index.count : o.geometry.attributes.position.count) / 3; }); return n; };
  const steps = [];
  for (let k = 0; k < frames.length; ++k) {
    mixer.setTime((k + 0.5) * clip.duration / frames.length);
    const shown = frames.map((n, i) => [i, n.scale.x]).filter(([, s]) => s > 0).map(([i]) => i);
    steps.push({ shown, triangles: shown.length === 1 ? triangles(frames[shown[0]]) : -1,
                 offset: frames[k].userData.offset });
  }
  return { nodes: frames.length, duration: clip.duration, steps };
});
</script>
"""


def main(hs, work):
    node = shutil.which("node")
    if not (os.access("/usr/bin/chromium", os.X_OK) and node and os.path.isdir(os.path.join(MODULES, "three"))
            and os.path.isdir(os.path.join(MODULES, "gltf-validator"))):
        print("skipped: needs chromium, node and tests/web's npm packages (scripts/setup.sh installs them)")
        return 77
    os.makedirs(work, exist_ok=True)
    seed = os.environ.get("HS_TEST_SEED", "1")
    torus = os.path.join(work, "torus3.hsc")
    run(hs, "mesh", "--sites", "6500", "--seed", seed, "-q", "-o", torus)
    glb = os.path.join(work, "sweep.glb")
    reports = [json.loads(line) for line in run(hs, "slice", torus, "--sweep", "0.1:6.6:100", "--backend", "serial",
                                                "-o", glb, "--json").splitlines()]
    triangles = sum(r["triangles"] for r in reports)
    size = os.path.getsize(glb)
    per = size / (triangles / 10000.0)
    check(per <= 100 * 1024, "a 100-offset sweep of the paper's torus: %.0f KB, %.1f KB per 10,000 triangles (<= 100)" %
          (size / 1024, per / 1024))

    v = json.loads(run(node, "-e", VALIDATE, MODULES, glb))
    check(v.get("errors") == 0 and v.get("warnings") == 0,
          "Khronos' validator: %s errors, %s warnings %s" % (v.get("errors"), v.get("warnings"), v.get("messages", v)))

    open(os.path.join(work, "three.html"), "w").write(PAGE)
    link = os.path.join(work, "node_modules")
    if not os.path.exists(link):
        os.symlink(MODULES, link)
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=work)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    b = cdp.Browser(offline=False)
    try:
        b.open("http://127.0.0.1:%d/three.html" % server.server_address[1])
        r = b.eval("window.loaded")
        check(r["nodes"] == len(reports), "three.js's GLTFLoader loads %d nodes (the sweep's %d offsets)" %
              (r["nodes"], len(reports)))
        alone = all(s["shown"] == [k] for k, s in enumerate(r["steps"]))
        same = all(s["triangles"] == rep["triangles"] for s, rep in zip(r["steps"], reports))
        check(alone and same, "stepping its animation shows each offset alone, with the engine's triangles")
    finally:
        b.close()
        server.shutdown()
    return status()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
