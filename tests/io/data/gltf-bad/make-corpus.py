#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the malformed glTF corpus beside this script and its MANIFEST (file, error code,
# text the located message must contain); run it again after changing a case.
import base64, json, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))
cases = []

def buffer_bytes(times=(0.0, 1.0), quats=((0, 0, 0, 1), (0, 0.7071068, 0, 0.7071068))):
    data = struct.pack('<%df' % len(times), *times)
    for q in quats:
        data += struct.pack('<4f', *q)
    return data

def base(data=None):
    data = buffer_bytes() if data is None else data
    return {
        'asset': {'version': '2.0'},
        'nodes': [{'name': 'root'}],
        'buffers': [{'byteLength': len(data),
                     'uri': 'data:application/octet-stream;base64,' + base64.b64encode(data).decode()}],
        'bufferViews': [{'buffer': 0, 'byteLength': 8}, {'buffer': 0, 'byteOffset': 8, 'byteLength': 32}],
        'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': 2, 'type': 'SCALAR'},
                      {'bufferView': 1, 'componentType': 5126, 'count': 2, 'type': 'VEC4'}],
        'animations': [{'channels': [{'sampler': 0, 'target': {'node': 0, 'path': 'rotation'}}],
                        'samplers': [{'input': 0, 'output': 1}]}],
    }

def gltf(name, doc, code, expect, text=None):
    with open(os.path.join(HERE, name), 'w') as f:
        f.write(text if text is not None else json.dumps(doc, indent=1) + '\n')
    cases.append((name, code, expect))

def glb(name, header, chunks, code, expect, raw=None):
    if raw is None:
        body = b''.join(struct.pack('<II', len(c), t) + c for t, c in chunks)
        magic, version, length = header
        raw = struct.pack('<4sII', magic, version, 12 + len(body) if length is None else length) + body
    with open(os.path.join(HERE, name), 'wb') as f:
        f.write(raw)
    cases.append((name, code, expect))

def json_chunk(doc):
    text = json.dumps(doc).encode()
    return text + b' ' * (-len(text) % 4)

def edit(fn):
    d = base()
    fn(d)
    return d

gltf('syntax.gltf', None, 'PARSE', ':4:', text='{\n "asset": {"version": "2.0"},\n "nodes": [\n  {"name": "a",}\n ]\n}\n')
gltf('depth.gltf', None, 'LIMIT', 'deep',
     text='{"asset": {"version": "2.0"}, "extras": ' + '[' * 70 + ']' * 70 + '}\n')
gltf('not-object.gltf', None, 'INVALID', '/: expected a JSON object', text='[1, 2]\n')
gltf('no-asset.gltf', edit(lambda d: d.pop('asset')), 'INVALID', '/: “asset” is missing')
gltf('version-3.gltf', edit(lambda d: d['asset'].update(version='3.0')), 'UNSUPPORTED', '/asset/version')
gltf('required-extension.gltf', edit(lambda d: d.update(extensionsRequired=['EXT_meshopt_compression'])),
     'UNSUPPORTED', '/extensionsRequired/0')
gltf('bad-base64.gltf', edit(lambda d: d['buffers'][0].update(uri='data:application/octet-stream;base64,AAA*AAAA')),
     'INVALID', '/buffers/0/uri: invalid base64')
gltf('missing-bin.gltf', edit(lambda d: d['buffers'][0].update(uri='missing%20buffer.bin')),
     'INVALID', '/buffers/0/uri: cannot read external buffer')
gltf('buffer-too-short.gltf', edit(lambda d: d['buffers'][0].update(byteLength=100)),
     'INVALID', '/buffers/0: byteLength is 100')
gltf('view-outside-buffer.gltf', edit(lambda d: d['bufferViews'][1].update(byteLength=40)),
     'INVALID', '/bufferViews/1/byteLength')
gltf('accessor-outside-view.gltf', edit(lambda d: d['accessors'][1].update(count=3)),
     'INVALID', '/accessors/1/count')
gltf('misaligned-offset.gltf', edit(lambda d: d['accessors'][1].update(byteOffset=2)),
     'INVALID', '/accessors/1/byteOffset')
gltf('stride-too-small.gltf', edit(lambda d: d['bufferViews'][1].update(byteStride=8)),
     'INVALID', '/accessors/1/bufferView: byteStride 8')
gltf('time-component-type.gltf', edit(lambda d: d['accessors'][0].update(componentType=5123)),
     'INVALID', '/accessors/0/componentType')
gltf('rotation-type.gltf', edit(lambda d: d['accessors'][1].update(type='VEC3')),
     'INVALID', '/accessors/1/type')
gltf('count-mismatch.gltf', edit(lambda d: d['accessors'][1].update(count=1)),
     'INVALID', '/animations/0/samplers/0/output: 1 output elements for 2 times')
gltf('cubic-count.gltf', edit(lambda d: d['animations'][0]['samplers'][0].update(interpolation='CUBICSPLINE')),
     'INVALID', '/animations/0/samplers/0/output: 2 output elements for 2 times; CUBICSPLINE')
gltf('bad-interpolation.gltf', edit(lambda d: d['animations'][0]['samplers'][0].update(interpolation='SMOOTH')),
     'INVALID', '/animations/0/samplers/0/interpolation')

def set_buffer(d, data):
    d['buffers'][0] = {'byteLength': len(data),
                       'uri': 'data:application/octet-stream;base64,' + base64.b64encode(data).decode()}

gltf('times-decreasing.gltf', edit(lambda d: set_buffer(d, buffer_bytes(times=(1.0, 0.5)))),
     'INVALID', '/accessors/0: time 1 (0.5) is not after')
gltf('time-negative.gltf', edit(lambda d: set_buffer(d, buffer_bytes(times=(-1.0, 0.5)))),
     'INVALID', '/accessors/0: time 0 (-1) is negative')
gltf('time-nan.gltf', edit(lambda d: set_buffer(d, buffer_bytes(times=(0.0, float('nan'))))),
     'INVALID', '/accessors/0: element 1 is not a finite number')
gltf('rotation-infinite.gltf',
     edit(lambda d: set_buffer(d, buffer_bytes(quats=((0, 0, 0, 1), (float('inf'), 0, 0, 1))))),
     'INVALID', '/accessors/1: element 1 is not a finite number')
gltf('rotation-zero.gltf',
     edit(lambda d: set_buffer(d, buffer_bytes(quats=((0, 0, 0, 1), (0, 0, 0, 0))))),
     'INVALID', '/accessors/1: rotation 1 is a zero quaternion')
gltf('node-cycle.gltf', edit(lambda d: d.update(nodes=[{'name': 'a', 'children': [1]},
                                                       {'name': 'b', 'children': [0]}])),
     'INVALID', 'cycle')
gltf('two-parents.gltf', edit(lambda d: d.update(nodes=[{'children': [2]}, {'children': [2]}, {}])),
     'INVALID', '/nodes/1/children/0: node 2 already has parent 0')
gltf('own-child.gltf', edit(lambda d: d.update(nodes=[{'children': [0]}])),
     'INVALID', '/nodes/0/children/0: node 0 is its own child')
gltf('child-index.gltf', edit(lambda d: d.update(nodes=[{'children': [7]}])),
     'INVALID', '/nodes/0/children/0: not a node index')
gltf('target-node-index.gltf', edit(lambda d: d['animations'][0]['channels'][0]['target'].update(node=5)),
     'INVALID', '/animations/0/channels/0/target/node')
gltf('sampler-index.gltf', edit(lambda d: d['animations'][0]['channels'][0].update(sampler=3)),
     'INVALID', '/animations/0/channels/0/sampler')
gltf('accessor-index.gltf', edit(lambda d: d['animations'][0]['samplers'][0].update(input=9)),
     'INVALID', '/animations/0/samplers/0/input: accessor 9 does not exist')
gltf('duplicate-channel.gltf',
     edit(lambda d: d['animations'][0]['channels'].append({'sampler': 0, 'target': {'node': 0, 'path': 'rotation'}})),
     'INVALID', '/animations/0/channels/1/target: a second rotation channel')
gltf('matrix-not-affine.gltf', edit(lambda d: d['nodes'][0].update(matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2])),
     'INVALID', '/nodes/0/matrix: not an affine')
gltf('matrix-and-trs.gltf', edit(lambda d: d['nodes'][0].update(matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
                                                               translation=[1, 2, 3])),
     'INVALID', '/nodes/0/matrix: a node has either a matrix')
gltf('node-rotation-zero.gltf', edit(lambda d: d['nodes'][0].update(rotation=[0, 0, 0, 0])),
     'INVALID', '/nodes/0/rotation')
gltf('node-translation-string.gltf', edit(lambda d: d['nodes'][0].update(translation=[0, "1", 0])),
     'INVALID', '/nodes/0/translation/1: expected a finite number')
gltf('sparse-indices.gltf',
     edit(lambda d: (d['bufferViews'].append({'buffer': 0, 'byteLength': 4}),
                     d['accessors'][1].update(sparse={'count': 2, 'indices': {'bufferView': 2, 'componentType': 5123},
                                                      'values': {'bufferView': 1}}))),
     'INVALID', '/accessors/1/sparse/indices: index 0 at position 1 is not increasing')

# Binary containers.
good_json = base()
bin_data = buffer_bytes()
good_json['buffers'] = [{'byteLength': len(bin_data)}]
glb('glb-truncated-header.glb', None, None, 'PARSE', 'GLB header: 8 bytes, 12 needed', raw=b'glTF\x02\x00\x00\x00')
glb('glb-version-1.glb', (b'glTF', 1, None), [(0x4E4F534A, json_chunk(good_json))], 'UNSUPPORTED', 'GLB header: version 1')
glb('glb-length-mismatch.glb', (b'glTF', 2, 4000), [(0x4E4F534A, json_chunk(good_json)), (0x004E4942, bin_data)],
    'PARSE', 'GLB header: length 4000')
glb('glb-first-chunk-bin.glb', (b'glTF', 2, None), [(0x004E4942, bin_data), (0x4E4F534A, json_chunk(good_json))],
    'PARSE', 'the first chunk must be JSON')
raw = bytearray(struct.pack('<4sII', b'glTF', 2, 0) + struct.pack('<II', 5000, 0x4E4F534A) + json_chunk(good_json))
struct.pack_into('<I', raw, 8, len(raw))
glb('glb-chunk-overrun.glb', None, None, 'PARSE', 'GLB chunk 0 at byte 12: length 5000 runs past', raw=bytes(raw))
glb('glb-no-bin-chunk.glb', (b'glTF', 2, None), [(0x4E4F534A, json_chunk(good_json))],
    'INVALID', '/buffers/0: no “uri” and no GLB binary chunk')
glb('glb-no-magic.glb', None, None, 'PARSE', 'no “glTF” magic', raw=json_chunk(good_json))
jc = json_chunk(good_json)[:-1] + b'\x00'
glb('glb-json-nul.glb', (b'glTF', 2, None), [(0x4E4F534A, jc + b'\x00' * (-len(jc) % 4)), (0x004E4942, bin_data)],
    'PARSE', 'glb-json-nul.glb:1:')

with open(os.path.join(HERE, 'MANIFEST'), 'w') as f:
    f.write('# file\terror code (B_IO_ERROR_...)\ttext the message must contain after "FILE"\n')
    for name, code, expect in cases:
        f.write('%s\t%s\t%s\n' % (name, code, expect))
print(len(cases), 'cases')
