// Shows a semcollapse glb coloured by class (its materials) and, for a clicked face, the class
// and instance its EXT_mesh_features feature id points to in the EXT_structural_metadata
// property table, and its confidence (label share, point count) when the file's property
// attributes give it. Load a file with ?file=URL, the file input, or drag and drop.
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

const view = document.getElementById("view");
const status = document.getElementById("status");
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1d2026);
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(0.4, 1, 0.6);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 1e6);
const controls = new OrbitControls(camera, renderer.domElement);
controls.addEventListener("change", render);
let model = null;
let tables = [];  // decoded property tables: [{class_code, class_name, instance}]
let propertyAttributes = [];  // per property attribute: {property: {attribute, noData}}

function render() {
  renderer.render(scene, camera);
}

function resize() {
  renderer.setSize(window.innerWidth, window.innerHeight);
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  render();
}
window.addEventListener("resize", resize);

// ---- EXT_structural_metadata: the GLB's chunks and its property tables

function glbChunks(buffer) {
  const data = new DataView(buffer);
  if (data.getUint32(0, true) !== 0x46546c67) throw new Error("not a binary glTF (.glb) file");
  const jsonLength = data.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 20, jsonLength)));
  const binStart = 20 + jsonLength + 8;
  const binLength = binStart <= buffer.byteLength ? data.getUint32(20 + jsonLength, true) : 0;
  return { json, bin: new Uint8Array(buffer, binStart, binLength) };
}

function decodeTables({ json, bin }) {
  const metadata = json.extensions?.EXT_structural_metadata;
  if (!metadata) return [];
  const view = (index) => {
    const v = json.bufferViews[index];
    return bin.slice(v.byteOffset ?? 0, (v.byteOffset ?? 0) + v.byteLength);  // a copy: aligned for typed arrays
  };
  return metadata.propertyTables.map((table) => {
    const column = {};
    for (const [name, property] of Object.entries(table.properties)) {
      const definition = metadata.schema.classes[table.class].properties[name];
      if (definition.type === "STRING") {
        const offsets = new Uint32Array(view(property.stringOffsets).buffer);
        const text = view(property.values);
        column[name] = Array.from({ length: table.count }, (_, i) =>
          new TextDecoder().decode(text.subarray(offsets[i], offsets[i + 1])));
      } else if (definition.componentType === "INT32") {
        column[name] = Array.from(new Int32Array(view(property.values).buffer));
      }
    }
    return column;
  });
}

/// Each property attribute's vertex attribute (as GLTFLoader names it: lower case) and noData per property.
function decodePropertyAttributes({ json }) {
  const metadata = json.extensions?.EXT_structural_metadata;
  return (metadata?.propertyAttributes ?? []).map((attribute) => Object.fromEntries(
    Object.entries(attribute.properties).map(([name, property]) => [name, {
      attribute: property.attribute.toLowerCase(),
      noData: metadata.schema.classes[attribute.class].properties[name].noData,
    }])));
}

// ---- loading

function showLegend(materials) {
  const legend = document.getElementById("legend");
  legend.replaceChildren(...materials.map((material) => {
    const item = document.createElement("li");
    const swatch = document.createElement("span");
    swatch.style.background = "#" + material.color.getHexString(THREE.SRGBColorSpace);
    item.append(swatch, material.name);
    return item;
  }));
}

async function load(buffer, name) {
  const chunks = glbChunks(buffer);
  tables = decodeTables(chunks);
  propertyAttributes = decodePropertyAttributes(chunks);
  const gltf = await new GLTFLoader().parseAsync(buffer, "");
  if (model) scene.remove(model);
  highlight.removeFromParent();
  model = gltf.scene;
  scene.add(model);
  const materials = new Map();
  model.traverse((object) => {
    if (object.isMesh) materials.set(object.material.name, object.material);
  });
  showLegend([...materials.values()]);
  const georeference = model.userData.georeference;
  document.getElementById("origin").textContent = georeference
    ? `Origin ${georeference.origin.map((c) => c.toFixed(2)).join(", ")}${georeference.crs ? " (" + georeference.crs + ")" : ""}`
    : "";
  // Looking down from above the middle of the model, slightly tilted.
  const box = new THREE.Box3().setFromObject(model);
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3()).length();
  camera.position.copy(centre).add(new THREE.Vector3(0, size * 1.1, size * 0.35));
  camera.near = size / 1000;
  camera.far = size * 10;
  controls.target.copy(centre);
  controls.update();
  resize();
  status.textContent = `${name}: ${tables[0]?.class_code.length ?? 0} features`;
  status.className = "";
}

async function loadUrl(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${response.statusText}`);
  await load(await response.arrayBuffer(), url.split("/").pop());
}

function failed(error) {
  status.textContent = String(error.message ?? error);
  status.className = "error";
}

document.getElementById("file").addEventListener("change", (event) => {
  const file = event.target.files[0];
  if (file) file.arrayBuffer().then((b) => load(b, file.name)).catch(failed);
});
window.addEventListener("dragover", (event) => event.preventDefault());
window.addEventListener("drop", (event) => {
  event.preventDefault();
  const file = event.dataTransfer.files[0];
  if (file) file.arrayBuffer().then((b) => load(b, file.name)).catch(failed);
});

// ---- picking

/// The values of a mesh's property attributes at a vertex: {property: value, null for noData}.
function vertexProperties(object, vertex) {
  const values = {};
  for (const index of object.userData.gltfExtensions?.EXT_structural_metadata?.propertyAttributes ?? []) {
    for (const [name, { attribute, noData }] of Object.entries(propertyAttributes[index] ?? {})) {
      const column = object.geometry.getAttribute(attribute);
      if (column) values[name] = column.getX(vertex) === noData ? null : column.getX(vertex);
    }
  }
  return values;
}

/// The feature of the face under a canvas pixel: {classCode, className, instance, object, id,
/// properties (of its property attributes)}, or null.
function pick(x, y) {
  if (!model) return null;
  const ndc = new THREE.Vector2((x / window.innerWidth) * 2 - 1, -(y / window.innerHeight) * 2 + 1);
  const raycaster = new THREE.Raycaster();
  raycaster.setFromCamera(ndc, camera);
  const hit = raycaster.intersectObject(model, true)[0];
  if (!hit) return null;
  const featureIds = hit.object.geometry.getAttribute("_feature_id_0");  // GLTFLoader lowercases custom names
  const extension = hit.object.userData.gltfExtensions?.EXT_mesh_features;
  if (!featureIds || !extension) return { classCode: null, className: hit.object.material.name, instance: null };
  const id = featureIds.getX(hit.face.a);  // the same on the face's three corners
  const table = tables[extension.featureIds[0].propertyTable];
  return { classCode: table.class_code[id], className: table.class_name[id], instance: table.instance[id],
           object: hit.object, id, properties: vertexProperties(hit.object, hit.face.a) };
}

// The picked feature's faces (a class's instance), drawn over the model.
const highlight = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial({
  color: 0xffe14d, transparent: true, opacity: 0.6, side: THREE.DoubleSide, depthTest: false }));
highlight.renderOrder = 1;

function showFeature(object, id) {
  highlight.removeFromParent();
  if (!object) return;
  const position = object.geometry.getAttribute("position");
  const featureIds = object.geometry.getAttribute("_feature_id_0");
  const corners = [];
  for (let v = 0; v < position.count; v++) {
    if (featureIds.getX(v) === id) corners.push(position.getX(v), position.getY(v), position.getZ(v));
  }
  highlight.geometry.dispose();
  highlight.geometry = new THREE.BufferGeometry();
  highlight.geometry.setAttribute("position", new THREE.Float32BufferAttribute(corners, 3));
  object.add(highlight);
}

/// A face's confidence as text, when the file has it ("" otherwise).
function confidenceText({ label_share: share, point_count: count }) {
  if (share === undefined && count === undefined) return "";
  if (count === 0 || share === null) return "\nNo points: no label share";
  const points = count === undefined ? "" : `${count} point${count === 1 ? "" : "s"}`;
  return share === undefined ? `\n${points}` : `\nLabel share ${share.toFixed(2)}${points && " of " + points}`;
}

renderer.domElement.addEventListener("click", (event) => {
  const feature = pick(event.clientX, event.clientY);
  showFeature(feature?.object, feature?.id);
  render();
  const text = !feature ? "No face there."
    : feature.classCode === null ? `Material ${feature.className} (no feature ids)`
      : `Class ${feature.classCode} ${feature.className}\nInstance ${feature.instance === -1 ? "none" : feature.instance}`
        + confidenceText(feature.properties);
  document.getElementById("pick").textContent = text;
});

window.viewer = { pick, loaded: null };
const url = new URLSearchParams(location.search).get("file");
window.viewer.loaded = url ? loadUrl(url).catch(failed) : Promise.resolve();
resize();
