#!/usr/bin/env node
// Writes the glTF test models with glTF-Transform (a library independent of gyrogl's loader),
// deterministically (no randomness, no dates):
//
//   node scripts/make-gltf-fixtures.js    writes test/fixtures/gltf/
//
//   scene.gltf + scene.bin + checker.png  a node tree of three levels (translation, rotation
//                                         and scale on some nodes, a matrix on one), a
//                                         textured box, a red pyramid, a green box
//   scene.glb                             the same, in one binary file (glTF-Transform
//                                         writes the matrix as translation, rotation, scale)
//   scene-embedded.gltf                   the same, buffers and image as data: URIs
//   rocket.glb                            a model "of a student's own": blue body, red nose
//                                         cone towards +z, yellow fins, 4 units long
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { Document, NodeIO } from '@gltf-transform/core';
import { Box } from '../src/extras/Box.js';
import { Cone } from '../src/extras/Cone.js';
import { Cylinder } from '../src/extras/Cylinder.js';

const OUT = new URL('../test/fixtures/gltf/', import.meta.url);

/** A 64×64 PNG: 8×8 squares of orange and teal, a white corner square at the top left. */
export function checkerPNG() {
  const png = new PNG({ width: 64, height: 64 });
  for (let y = 0; y < 64; y++) {
    for (let x = 0; x < 64; x++) {
      const corner = x < 8 && y < 8;
      const odd = (Math.floor(x / 8) + Math.floor(y / 8)) % 2 === 1;
      const c = corner ? [255, 255, 255] : odd ? [240, 140, 20] : [20, 150, 160];
      png.data.set([...c, 255], (y * 64 + x) * 4);
    }
  }
  return PNG.sync.write(png);
}

// A rotation of 45° about z, uniform scale 0.8, then a move by (1, 0.2, 0), as one matrix
// (column-major, as glTF stores it).
const C = 0.8 * Math.cos(Math.PI / 4);
const S = 0.8 * Math.sin(Math.PI / 4);
const ARM_MATRIX = [C, S, 0, 0, -S, C, 0, 0, 0, 0, 0.8, 0, 1, 0.2, 0, 1];

/** A unit quaternion [x, y, z, w] for `angle` radians about the unit `axis`. */
const axisAngle = (axis, angle) => [...axis.map((a) => a * Math.sin(angle / 2)), Math.cos(angle / 2)];

/** A glTF-Transform mesh of one primitive from gyrogl primitive data. */
function meshOf(doc, buffer, name, data, material) {
  const accessor = (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const primitive = doc
    .createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', data.position))
    .setAttribute('NORMAL', accessor('VEC3', data.normal))
    .setAttribute('TEXCOORD_0', accessor('VEC2', data.uv))
    .setIndices(accessor('SCALAR', data.index))
    .setMaterial(material);
  return doc.createMesh(name).addPrimitive(primitive);
}

/** The test scene: three levels of nodes, every kind of local transform. */
function sceneDocument(imageURI) {
  const doc = new Document();
  const buffer = doc.createBuffer('scene').setURI('scene.bin');
  const texture = doc.createTexture('checker').setImage(checkerPNG()).setMimeType('image/png').setURI(imageURI);
  const textured = doc.createMaterial('checker').setBaseColorFactor([1, 0.9, 0.8, 1]).setBaseColorTexture(texture);
  const red = doc.createMaterial('red').setBaseColorFactor([0.85, 0.1, 0.1, 1]);
  const green = doc.createMaterial('green').setBaseColorFactor([0.1, 0.7, 0.2, 1]).setDoubleSided(true);

  const box = doc.createNode('box').setMesh(meshOf(doc, buffer, 'box', Box.build({ width: 1, height: 1, depth: 1 }), textured));
  box.setScale([1, 0.5, 0.75]).setRotation(axisAngle([1, 0, 0], 0.35)).setTranslation([0.2, 0, 0]);
  const arm = doc.createNode('arm').setMatrix(ARM_MATRIX).addChild(box);
  const pyramid = doc
    .createNode('pyramid')
    .setMesh(meshOf(doc, buffer, 'pyramid', Cone.build({ radius: 0.5, height: 0.9, radialSegments: 4 }), red))
    .setTranslation([-1, 0, 0.5]);
  const base = doc
    .createNode('base')
    .setTranslation([0.5, -0.25, 0])
    .setRotation(axisAngle([0, 1, 0], Math.PI / 6))
    .addChild(arm)
    .addChild(pyramid);
  const n = Math.hypot(0.2, 0.4, 0.3, 0.8);
  const free = doc
    .createNode('free')
    .setMesh(meshOf(doc, buffer, 'green box', Box.build({ width: 0.6, height: 0.6, depth: 0.6 }), green))
    .setTranslation([0, 1.3, -0.4])
    .setRotation([0.2 / n, 0.4 / n, 0.3 / n, 0.8 / n]);
  doc.createScene('scene').addChild(base).addChild(free);
  return doc;
}

/** The rocket: body along z, nose cone at +z, three fins at the tail. */
function rocketDocument() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const material = (name, color) => doc.createMaterial(name).setBaseColorFactor(color);
  const blue = material('body', [0.15, 0.35, 0.85, 1]);
  const red = material('nose', [0.9, 0.15, 0.1, 1]);
  const yellow = material('fins', [0.95, 0.75, 0.1, 1]);
  // Cylinder and Cone stand along y: a quarter turn about x lays them along z.
  const alongZ = axisAngle([1, 0, 0], Math.PI / 2);
  const body = doc.createNode('body').setMesh(meshOf(doc, buffer, 'body', Cylinder.build({ radiusTop: 0.4, radiusBottom: 0.4, height: 2.6, radialSegments: 24 }), blue)).setRotation(alongZ);
  const nose = doc.createNode('nose').setMesh(meshOf(doc, buffer, 'nose', Cone.build({ radius: 0.4, height: 1.2, radialSegments: 24 }), red)).setRotation(alongZ).setTranslation([0, 0, 1.9]);
  const finMesh = (i) => meshOf(doc, buffer, `fin ${i}`, Box.build({ width: 0.06, height: 0.9, depth: 0.8 }), yellow);
  const rocket = doc.createNode('rocket').addChild(body).addChild(nose);
  for (let i = 0; i < 3; i++) {
    const angle = (i * 2 * Math.PI) / 3;
    const fin = doc
      .createNode(`fin ${i}`)
      .setMesh(finMesh(i))
      .setRotation(axisAngle([0, 0, 1], angle))
      .setTranslation([-0.65 * Math.sin(angle), 0.65 * Math.cos(angle), -1.0]);
    rocket.addChild(fin);
  }
  doc.createScene('rocket').addChild(rocket);
  return doc;
}

/** JSON with every resource inlined as a base64 data: URI. */
function embedded(json, resources) {
  const out = structuredClone(json);
  const inline = (uri, type) => `data:${type};base64,${Buffer.from(resources[uri]).toString('base64')}`;
  for (const b of out.buffers) b.uri = inline(b.uri, 'application/octet-stream');
  for (const img of out.images ?? []) img.uri = inline(img.uri, img.mimeType ?? 'image/png');
  return out;
}

export async function writeFixtures() {
  mkdirSync(OUT, { recursive: true });
  const io = new NodeIO();
  const scene = await io.writeJSON(sceneDocument('checker.png'));
  // glTF-Transform stores every node as translation, rotation and scale: give "arm" its matrix.
  const arm = scene.json.nodes.find((n) => n.name === 'arm');
  delete arm.translation;
  delete arm.rotation;
  delete arm.scale;
  arm.matrix = ARM_MATRIX;
  writeFileSync(new URL('scene.gltf', OUT), JSON.stringify(scene.json, null, 1) + '\n');
  for (const [uri, bytes] of Object.entries(scene.resources)) writeFileSync(new URL(uri, OUT), bytes);
  writeFileSync(new URL('scene-embedded.gltf', OUT), JSON.stringify(embedded(scene.json, scene.resources)) + '\n');
  writeFileSync(new URL('scene.glb', OUT), await io.writeBinary(sceneDocument('checker.png')));
  writeFileSync(new URL('rocket.glb', OUT), await io.writeBinary(rocketDocument()));
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  await writeFixtures();
  console.log(`wrote ${fileURLToPath(OUT)}`);
}
