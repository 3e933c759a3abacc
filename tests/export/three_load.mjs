// three.js's GLTFLoader on one export, under node (no browser): parses the file, plays its clips
// with an AnimationMixer and prints JSON: the clips (name, duration, tracks), the balloon meshes
// and skinned meshes in the scene, and the world positions of the named objects at the given
// times. Textures are not decoded (node has no image decoder; the validator checks the images):
// a plugin hands the loader an empty texture for each.
//   node three_load.mjs NODE_MODULES FILE TIMES NAMES     (TIMES, NAMES comma-separated)
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, file, timesArg = '', namesArg = ''] = process.argv.slice(2);
const three = await import(pathToFileURL(path.join(modules, 'three/build/three.module.js')));
const { GLTFLoader } = await import(pathToFileURL(path.join(modules, 'three/examples/jsm/loaders/GLTFLoader.js')));

const data = await readFile(file);
const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
const loader = new GLTFLoader();
loader.register(() => ({ name: 'lahaut_no_image_decoding', loadTexture: () => Promise.resolve(new three.Texture()) }));
const gltf = await new Promise((resolve, reject) => loader.parse(buffer, '', resolve, reject));

const scene = gltf.scene;
let balloons = 0, skinned = 0, morphs = 0;
scene.traverse((o) => {
  if (o.isMesh && o.name.startsWith('balloon_')) balloons++;
  if (o.isSkinnedMesh) skinned++;
  if (o.isMesh && o.morphTargetInfluences && o.morphTargetInfluences.length === 2) morphs++;
});
const times = timesArg ? timesArg.split(',').map(Number) : [];
const names = namesArg ? namesArg.split(',') : [];
const positions = {};
const mixer = new three.AnimationMixer(scene);
for (const clip of gltf.animations) {
  const action = mixer.clipAction(clip);
  action.setLoop(three.LoopOnce, 1);  // the last frame holds at the end, no wrap to the first
  action.clampWhenFinished = true;
  action.play();
}
for (const t of times) {
  mixer.setTime(t);
  scene.updateMatrixWorld(true);
  for (const name of names) {
    const o = scene.getObjectByName(name);
    if (!o) continue;
    const p = new three.Vector3();
    o.getWorldPosition(p);
    (positions[name] ??= []).push([t, p.x, p.y, p.z]);
  }
}
console.log(JSON.stringify({
  clips: gltf.animations.map((c) => ({ name: c.name, duration: c.duration, tracks: c.tracks.length })),
  balloons, skinned, morphs, cameras: gltf.cameras.length, positions,
}));
