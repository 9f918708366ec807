// pcflow viewer: draws the clouds and meshes that runtime/html_viewer.cpp
// embedded in #pcflow-data (JSON; arrays as base64 little-endian Float32,
// Uint32 and Uint8) with WebGL, and reports its outcome in #pcflow-status:
// data-state="ready" once the first frame is drawn, "error" otherwise.
// Query parameters: webgl=0 (behave as if WebGL were unavailable),
// color=NAME (initial "colour by").
(function () {
  'use strict';

  const BACKGROUND = [0x18 / 255, 0x1a / 255, 0x1f / 255];
  const FIELD_OF_VIEW = 45 * Math.PI / 180;
  // Shades of layers with no colour column; Okabe-Ito, first a neutral grey.
  const LAYER_SHADES = [[200, 200, 200], [230, 159, 0], [86, 180, 233], [0, 158, 115],
    [240, 228, 66], [0, 114, 178], [213, 94, 0], [204, 121, 167]];
  const MISSING_SHADE = [80, 80, 80];  // NaN in a scalar column: kInvalidValueColor, as in Render
  // Colormaps as evenly spaced stops, interpolated linearly into 256 entries.
  const COLORMAP_STOPS = {
    viridis: [[68, 1, 84], [72, 40, 120], [62, 74, 137], [49, 104, 142], [38, 130, 142],
      [31, 158, 137], [53, 183, 121], [109, 205, 89], [180, 222, 44], [253, 231, 37]],
    coolwarm: [[59, 76, 192], [98, 130, 234], [141, 176, 254], [184, 208, 249], [221, 221, 221],
      [245, 196, 173], [244, 154, 123], [222, 96, 77], [180, 4, 38]],
    gray: [[0, 0, 0], [255, 255, 255]],
  };

  const $ = (id) => document.getElementById(id);
  const statusElement = $('pcflow-status');
  const query = new URLSearchParams(window.location.search);

  // ---- outcome ---------------------------------------------------------------

  let failed = false;
  function setStatus(state, text) {
    statusElement.dataset.state = state;
    statusElement.textContent = text;
  }
  function fail(error) {
    const message = error && error.message ? error.message : String(error);
    if (failed) return;
    failed = true;
    setStatus('error', 'error: ' + message);
    const box = $('pcflow-error');
    box.textContent = 'The viewer could not start.\n\n' + message;
    box.hidden = false;
    document.title = 'error: ' + message;
  }
  window.addEventListener('error', (event) => fail(event.error || event.message));
  window.addEventListener('unhandledrejection', (event) => fail(event.reason));

  // ---- embedded arrays -------------------------------------------------------

  function decodeBase64(text) {
    const binary = window.atob(text);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
    return bytes;
  }
  const float32s = (text) => new Float32Array(decodeBase64(text).buffer);
  const uint32s = (text) => new Uint32Array(decodeBase64(text).buffer);

  // ---- colours ---------------------------------------------------------------

  function colormapTable(name) {
    const stops = COLORMAP_STOPS[name] || COLORMAP_STOPS.viridis;
    const table = new Uint8Array(256 * 3);
    for (let i = 0; i < 256; ++i) {
      const x = i / 255 * (stops.length - 1);
      const k = Math.min(Math.floor(x), stops.length - 2);
      const f = x - k;
      for (let c = 0; c < 3; ++c) table[3 * i + c] = Math.round(stops[k][c] * (1 - f) + stops[k + 1][c] * f);
    }
    return table;
  }

  const formatCount = (n) => n.toLocaleString('en-US');
  function formatValue(x) {
    if (!Number.isFinite(x)) return String(x);
    const magnitude = Math.abs(x);
    if (magnitude !== 0 && (magnitude >= 1e6 || magnitude < 1e-3)) return x.toExponential(3);
    return String(Number(x.toPrecision(5)));
  }

  // ---- 4x4 matrices, column-major as WebGL takes them ------------------------

  function perspective(fovY, aspect, near, far) {
    const f = 1 / Math.tan(fovY / 2);
    const m = new Float32Array(16);
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (far + near) / (near - far);
    m[11] = -1;
    m[14] = 2 * far * near / (near - far);
    return m;
  }
  const subtract = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  function normalize(a) {
    const length = Math.hypot(a[0], a[1], a[2]) || 1;
    return [a[0] / length, a[1] / length, a[2] / length];
  }
  function lookAt(eye, target, up) {
    const z = normalize(subtract(eye, target));
    const x = normalize(cross(up, z));
    const y = cross(z, x);
    return new Float32Array([x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0,
      -dot(x, eye), -dot(y, eye), -dot(z, eye), 1]);
  }

  // ---- WebGL -----------------------------------------------------------------

  const POINT_VERTEX = `
    attribute vec3 aPosition;
    attribute vec3 aColor;
    uniform mat4 uView;
    uniform mat4 uProjection;
    uniform float uPointSize;
    uniform vec3 uDepthCue;  // near, far, strength
    varying vec3 vColor;
    void main() {
      vec4 eye = uView * vec4(aPosition, 1.0);
      gl_Position = uProjection * eye;
      gl_PointSize = uPointSize;
      float depth = clamp((-eye.z - uDepthCue.x) / (uDepthCue.y - uDepthCue.x), 0.0, 1.0);
      vColor = aColor * (1.0 - uDepthCue.z * depth);
    }`;
  // Round splats: fragments outside the unit disc are discarded; a slight
  // darkening towards the rim makes overlapping splats readable.
  const POINT_FRAGMENT = `
    precision mediump float;
    varying vec3 vColor;
    void main() {
      vec2 offset = gl_PointCoord * 2.0 - 1.0;
      float sqRadius = dot(offset, offset);
      if (sqRadius > 1.0) discard;
      gl_FragColor = vec4(vColor * (1.0 - 0.3 * sqRadius), 1.0);
    }`;
  const MESH_VERTEX = `
    attribute vec3 aPosition;
    attribute vec3 aColor;
    attribute vec3 aNormal;
    uniform mat4 uView;
    uniform mat4 uProjection;
    uniform vec3 uDepthCue;
    varying vec3 vColor;
    varying vec3 vNormal;
    void main() {
      vec4 eye = uView * vec4(aPosition, 1.0);
      gl_Position = uProjection * eye;
      vNormal = (uView * vec4(aNormal, 0.0)).xyz;
      float depth = clamp((-eye.z - uDepthCue.x) / (uDepthCue.y - uDepthCue.x), 0.0, 1.0);
      vColor = aColor * (1.0 - 0.5 * uDepthCue.z * depth);
    }`;
  // Two-sided headlight: meshes from files rarely agree on an orientation.
  const MESH_FRAGMENT = `
    precision mediump float;
    varying vec3 vColor;
    varying vec3 vNormal;
    void main() {
      vec3 light = normalize(vec3(0.3, 0.4, 1.0));
      float diffuse = abs(dot(normalize(vNormal), light));
      gl_FragColor = vec4(vColor * (0.25 + 0.75 * diffuse), 1.0);
    }`;

  function createContext(canvas) {
    if (query.get('webgl') === '0') return null;
    const attributes = { antialias: true, alpha: false, preserveDrawingBuffer: false };
    const gl2 = canvas.getContext('webgl2', attributes);
    if (gl2) return { gl: gl2, version: 2 };
    const gl1 = canvas.getContext('webgl', attributes) || canvas.getContext('experimental-webgl', attributes);
    return gl1 ? { gl: gl1, version: 1 } : null;
  }

  function compileProgram(gl, vertexSource, fragmentSource) {
    const program = gl.createProgram();
    for (const [type, source] of [[gl.VERTEX_SHADER, vertexSource], [gl.FRAGMENT_SHADER, fragmentSource]]) {
      const shader = gl.createShader(type);
      gl.shaderSource(shader, source);
      gl.compileShader(shader);
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error('shader: ' + gl.getShaderInfoLog(shader));
      gl.attachShader(program, shader);
    }
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error('shader link: ' + gl.getProgramInfoLog(program));
    const locations = { program };
    for (const name of ['aPosition', 'aColor', 'aNormal']) locations[name] = gl.getAttribLocation(program, name);
    for (const name of ['uView', 'uProjection', 'uPointSize', 'uDepthCue']) locations[name] = gl.getUniformLocation(program, name);
    return locations;
  }

  function arrayBuffer(gl, target, data) {
    const buffer = gl.createBuffer();
    gl.bindBuffer(target, buffer);
    gl.bufferData(target, data, gl.STATIC_DRAW);
    return buffer;
  }

  // Area-weighted vertex normals (the cross product's length is twice the area).
  function vertexNormals(positions, indices) {
    const normals = new Float32Array(positions.length);
    for (let t = 0; t < indices.length; t += 3) {
      const a = 3 * indices[t], b = 3 * indices[t + 1], c = 3 * indices[t + 2];
      const ab = [positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]];
      const ac = [positions[c] - positions[a], positions[c + 1] - positions[a + 1], positions[c + 2] - positions[a + 2]];
      const n = cross(ab, ac);
      for (const v of [a, b, c]) for (let k = 0; k < 3; ++k) normals[v + k] += n[k];
    }
    for (let v = 0; v < normals.length; v += 3) {
      const length = Math.hypot(normals[v], normals[v + 1], normals[v + 2]) || 1;
      for (let k = 0; k < 3; ++k) normals[v + k] /= length;
    }
    return normals;
  }

  // ---- the viewer ------------------------------------------------------------

  function start() {
    const data = JSON.parse($('pcflow-data').textContent);
    document.title = data.title;
    const canvas = $('pcflow-canvas');
    const context = createContext(canvas);
    if (!context) {
      throw new Error(query.get('webgl') === '0'
        ? 'WebGL is unavailable (disabled by ?webgl=0).'
        : 'WebGL is unavailable in this browser, or disabled. Open the page in a browser with WebGL enabled.');
    }
    const gl = context.gl;
    const uint32Indices = context.version === 2 || gl.getExtension('OES_element_index_uint') !== null;
    const pointProgram = compileProgram(gl, POINT_VERTEX, POINT_FRAGMENT);
    const meshProgram = compileProgram(gl, MESH_VERTEX, MESH_FRAGMENT);

    const layers = data.layers.map((source, index) => {
      const positions = float32s(source.positions);
      const layer = {
        name: source.name,
        points: source.points,
        shown: source.shown,
        triangles: source.triangles,
        shownTriangles: source.shownTriangles,
        vertexCount: positions.length / 3,
        shade: LAYER_SHADES[index % LAYER_SHADES.length],
        visible: true,
        columns: new Map(),  // column index -> Float32Array or Uint8Array
        positionBuffer: arrayBuffer(gl, gl.ARRAY_BUFFER, positions),
        colorBuffer: gl.createBuffer(),
        colors: new Uint8Array(positions.length),
      };
      for (const column of source.columns) {
        const kind = data.columns[column.column].kind;
        layer.columns.set(column.column, kind === 'rgb' ? decodeBase64(column.data) : float32s(column.data));
      }
      if (source.indices !== undefined) {
        let indices = uint32s(source.indices);
        layer.normalBuffer = arrayBuffer(gl, gl.ARRAY_BUFFER, vertexNormals(positions, indices));
        if (!uint32Indices) {
          if (layer.vertexCount > 65536) throw new Error(`mesh '${layer.name}' has too many vertices for this WebGL (no 32-bit indices)`);
          indices = new Uint16Array(indices);
        }
        layer.indexType = indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
        layer.indexCount = indices.length;
        layer.indexBuffer = arrayBuffer(gl, gl.ELEMENT_ARRAY_BUFFER, indices);
      }
      return layer;
    });

    // ---- view state ----
    const upAxis = { x: 0, y: 1, z: 2 }[data.up] ?? 2;
    const up = [0, 0, 0];
    up[upAxis] = 1;
    const across = [0, 0, 0], depthAxis = [0, 0, 0];  // spanning the horizontal plane
    across[(upAxis + 1) % 3] = 1;
    depthAxis[(upAxis + 2) % 3] = 1;
    const totalShown = layers.reduce((sum, layer) => sum + layer.shown, 0);
    const view = {};
    function resetView() {
      // The data lies in the unit ball (the embedding scales it so), which
      // this distance frames with a small margin.
      view.target = [0, 0, 0];
      view.distance = 1.1 / Math.sin(FIELD_OF_VIEW / 2);
      view.yaw = upAxis === 2 ? -Math.PI / 2 : 0;
      view.pitch = 0.35;
    }
    resetView();
    const state = {
      colorBy: -1,
      colormap: 'viridis',
      rangeMode: 'robust',
      range: [0, 1],
      pointSize: Math.min(6, Math.max(1.5, Math.round(4 * Math.sqrt(50000 / Math.max(totalShown, 1))) / 2)),
      depthCue: true,
    };

    function eyePosition() {
      const c = Math.cos(view.pitch);
      const direction = [0, 1, 2].map((k) => c * Math.cos(view.yaw) * depthAxis[k] +
        c * Math.sin(view.yaw) * across[k] + Math.sin(view.pitch) * up[k]);
      return view.target.map((t, k) => t + view.distance * direction[k]);
    }

    // ---- colouring ----
    function recolor() {
      const column = state.colorBy >= 0 ? data.columns[state.colorBy] : null;
      const table = colormapTable(state.colormap);
      for (const layer of layers) {
        const out = layer.colors;
        const values = column ? layer.columns.get(state.colorBy) : undefined;
        const n = layer.vertexCount;
        if (!values) {
          for (let i = 0; i < n; ++i) out.set(layer.shade, 3 * i);
        } else if (column.kind === 'scalar') {
          // Embedded values are relative to column.offset (float precision).
          const lo = state.range[0] - column.offset, hi = state.range[1] - column.offset;
          const scale = hi > lo ? 255 / (hi - lo) : 0;
          for (let i = 0; i < n; ++i) {
            const v = values[i];
            if (Number.isNaN(v)) { out.set(MISSING_SHADE, 3 * i); continue; }
            const entry = 3 * Math.min(255, Math.max(0, Math.round((v - lo) * scale)));
            out[3 * i] = table[entry];
            out[3 * i + 1] = table[entry + 1];
            out[3 * i + 2] = table[entry + 2];
          }
        } else if (column.kind === 'direction') {
          // Normal map: each unit component from [-1, 1] to [0, 255].
          for (let i = 0; i < n; ++i) {
            const x = values[3 * i], y = values[3 * i + 1], z = values[3 * i + 2];
            const length = Math.hypot(x, y, z) || 1;
            out[3 * i] = Math.round(127.5 + 127.5 * x / length);
            out[3 * i + 1] = Math.round(127.5 + 127.5 * y / length);
            out[3 * i + 2] = Math.round(127.5 + 127.5 * z / length);
          }
        } else {
          out.set(values.subarray(0, 3 * n));
        }
        gl.bindBuffer(gl.ARRAY_BUFFER, layer.colorBuffer);
        gl.bufferData(gl.ARRAY_BUFFER, out, gl.DYNAMIC_DRAW);
      }
    }

    // ---- drawing ----
    function bindAttribute(location, buffer, size, type, normalized) {
      if (location < 0) return;
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, type, normalized, 0, 0);
    }
    function draw() {
      const ratio = window.devicePixelRatio || 1;
      const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
      const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
      if (canvas.width !== width || canvas.height !== height) {
        canvas.width = width;
        canvas.height = height;
      }
      gl.viewport(0, 0, width, height);
      gl.clearColor(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.enable(gl.DEPTH_TEST);

      const eye = eyePosition();
      const centreDistance = Math.hypot(eye[0], eye[1], eye[2]);
      const near = Math.max(1e-3 * view.distance, centreDistance - 1.05);
      const far = Math.max(near * 2, centreDistance + 1.05);
      const viewMatrix = lookAt(eye, view.target, up);
      const projection = perspective(FIELD_OF_VIEW, width / height, near, far);
      const depthCue = [Math.max(0, centreDistance - 1), centreDistance + 1, state.depthCue ? 0.55 : 0];

      for (const meshes of [true, false]) {
        const program = meshes ? meshProgram : pointProgram;
        gl.useProgram(program.program);
        gl.uniformMatrix4fv(program.uView, false, viewMatrix);
        gl.uniformMatrix4fv(program.uProjection, false, projection);
        gl.uniform3fv(program.uDepthCue, depthCue);
        if (!meshes) gl.uniform1f(program.uPointSize, state.pointSize * ratio);
        // Points on a surface should win over the surface itself.
        if (meshes) gl.enable(gl.POLYGON_OFFSET_FILL); else gl.disable(gl.POLYGON_OFFSET_FILL);
        gl.polygonOffset(1, 1);
        for (const layer of layers) {
          if (!layer.visible || (layer.indexBuffer !== undefined) !== meshes) continue;
          bindAttribute(program.aPosition, layer.positionBuffer, 3, gl.FLOAT, false);
          bindAttribute(program.aColor, layer.colorBuffer, 3, gl.UNSIGNED_BYTE, true);
          if (meshes) {
            bindAttribute(program.aNormal, layer.normalBuffer, 3, gl.FLOAT, false);
            gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, layer.indexBuffer);
            gl.drawElements(gl.TRIANGLES, layer.indexCount, layer.indexType, 0);
          } else {
            gl.drawArrays(gl.POINTS, 0, layer.vertexCount);
          }
        }
        for (const location of [program.aPosition, program.aColor, program.aNormal]) {
          if (location >= 0) gl.disableVertexAttribArray(location);
        }
      }
    }
    let drawPending = false;
    function requestDraw() {
      if (drawPending) return;
      drawPending = true;
      window.requestAnimationFrame(() => {
        drawPending = false;
        try { draw(); } catch (error) { fail(error); }
      });
    }

    // ---- panel ----
    function updateCount() {
      let points = 0, shown = 0;
      for (const layer of layers) {
        if (!layer.visible) continue;
        points += layer.points;
        shown += layer.shown;
      }
      $('pcflow-count').textContent = shown === points
        ? `showing ${formatCount(shown)} points`
        : `showing ${formatCount(shown)} of ${formatCount(points)} points`;
    }

    const layerBoxes = layers.map((layer, index) => {
      const label = document.createElement('label');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.checked = true;
      box.addEventListener('change', () => { layer.visible = box.checked; updateCount(); requestDraw(); });
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = `rgb(${layer.shade.join(',')})`;
      const name = document.createElement('span');
      name.textContent = layer.name;
      const meta = document.createElement('span');
      meta.className = 'meta';
      meta.textContent = layer.indexBuffer !== undefined
        ? `${formatCount(layer.shownTriangles)} tri`
        : (layer.shown === layer.points ? formatCount(layer.points) : `${formatCount(layer.shown)} / ${formatCount(layer.points)}`);
      meta.title = `${formatCount(layer.shown)} of ${formatCount(layer.points)} points` +
        (layer.indexBuffer !== undefined ? `, ${formatCount(layer.shownTriangles)} of ${formatCount(layer.triangles)} triangles` : '');
      label.append(box, swatch, name, meta);
      label.title = index < 9 ? `key ${index + 1}: only this layer` : '';
      $('pcflow-layers').append(label);
      return box;
    });
    function showOnly(index) {
      layers.forEach((layer, k) => { layer.visible = index < 0 || k === index; layerBoxes[k].checked = layer.visible; });
      updateCount();
      requestDraw();
    }

    const colorBySelect = $('pcflow-color-by');
    colorBySelect.append(new Option('none', '-1'));
    data.columns.forEach((column, index) => {
      const kind = column.kind === 'scalar' ? '' : column.kind === 'direction' ? ' (normal map)' : ' (colour)';
      colorBySelect.append(new Option(column.name + kind, String(index)));
    });

    function rangeFor(mode, column) {
      if (mode === 'full') return [column.min, column.max];
      return [column.p01, column.p99];
    }
    function updateScalarPanel() {
      const column = state.colorBy >= 0 ? data.columns[state.colorBy] : null;
      const scalar = column !== null && column.kind === 'scalar';
      $('pcflow-scalar').hidden = !scalar;
      if (!scalar) return;
      $('pcflow-range-lo').value = state.range[0];
      $('pcflow-range-hi').value = state.range[1];
      $('pcflow-bar-lo').textContent = formatValue(state.range[0]);
      $('pcflow-bar-mid').textContent = formatValue((state.range[0] + state.range[1]) / 2);
      $('pcflow-bar-hi').textContent = formatValue(state.range[1]);
      const bar = $('pcflow-colorbar');
      const context2d = bar.getContext('2d');
      const image = context2d.createImageData(256, 1);
      const table = colormapTable(state.colormap);
      for (let i = 0; i < 256; ++i) {
        image.data.set(table.subarray(3 * i, 3 * i + 3), 4 * i);
        image.data[4 * i + 3] = 255;
      }
      context2d.putImageData(image, 0, 0);
    }
    function selectColumn(index) {
      state.colorBy = index;
      colorBySelect.value = String(index);
      const column = index >= 0 ? data.columns[index] : null;
      if (column && column.kind === 'scalar') {
        state.rangeMode = state.rangeMode === 'custom' ? 'robust' : state.rangeMode;
        $('pcflow-range-mode').value = state.rangeMode;
        state.range = rangeFor(state.rangeMode, column);
      }
      updateScalarPanel();
      recolor();
      requestDraw();
    }
    colorBySelect.addEventListener('change', () => selectColumn(Number(colorBySelect.value)));
    $('pcflow-colormap').addEventListener('change', (event) => {
      state.colormap = event.target.value;
      updateScalarPanel();
      recolor();
      requestDraw();
    });
    $('pcflow-range-mode').addEventListener('change', (event) => {
      state.rangeMode = event.target.value;
      if (state.rangeMode !== 'custom') state.range = rangeFor(state.rangeMode, data.columns[state.colorBy]);
      updateScalarPanel();
      recolor();
      requestDraw();
    });
    for (const [id, end] of [['pcflow-range-lo', 0], ['pcflow-range-hi', 1]]) {
      $(id).addEventListener('change', (event) => {
        const value = Number(event.target.value);
        if (!Number.isFinite(value)) return;
        state.range[end] = value;
        state.rangeMode = 'custom';
        $('pcflow-range-mode').value = 'custom';
        updateScalarPanel();
        recolor();
        requestDraw();
      });
    }

    const sizeSlider = $('pcflow-point-size');
    function setPointSize(size) {
      state.pointSize = Math.min(16, Math.max(1, size));
      sizeSlider.value = state.pointSize;
      $('pcflow-point-size-value').textContent = state.pointSize.toFixed(1);
      requestDraw();
    }
    sizeSlider.addEventListener('input', () => setPointSize(Number(sizeSlider.value)));
    $('pcflow-depth-cue').addEventListener('change', (event) => { state.depthCue = event.target.checked; requestDraw(); });
    $('pcflow-reset').addEventListener('click', () => { resetView(); requestDraw(); });
    $('pcflow-collapse').addEventListener('click', (event) => {
      const panel = $('pcflow-panel');
      panel.classList.toggle('collapsed');
      event.target.innerHTML = panel.classList.contains('collapsed') ? '&#x2b;' : '&#x2212;';
    });

    // ---- mouse, wheel, keys ----
    let drag = null;
    canvas.addEventListener('pointerdown', (event) => {
      drag = { x: event.clientX, y: event.clientY, pan: event.button === 2 || event.button === 1 || event.shiftKey };
      canvas.setPointerCapture(event.pointerId);
      canvas.classList.add('dragging');
      canvas.focus();
    });
    canvas.addEventListener('pointermove', (event) => {
      if (!drag) return;
      const dx = event.clientX - drag.x, dy = event.clientY - drag.y;
      drag.x = event.clientX;
      drag.y = event.clientY;
      if (drag.pan) {
        // Move the target so that the data follows the pointer at the target's depth.
        const perPixel = 2 * view.distance * Math.tan(FIELD_OF_VIEW / 2) / Math.max(1, canvas.clientHeight);
        const eye = eyePosition();
        const forward = normalize(subtract(view.target, eye));
        const right = normalize(cross(forward, up));
        const screenUp = cross(right, forward);
        view.target = view.target.map((t, k) => t - perPixel * (dx * right[k] - dy * screenUp[k]));
      } else {
        view.yaw -= dx * 0.008;
        view.pitch = Math.min(1.55, Math.max(-1.55, view.pitch + dy * 0.008));
      }
      requestDraw();
    });
    const endDrag = () => { drag = null; canvas.classList.remove('dragging'); };
    canvas.addEventListener('pointerup', endDrag);
    canvas.addEventListener('pointercancel', endDrag);
    canvas.addEventListener('contextmenu', (event) => event.preventDefault());
    canvas.addEventListener('wheel', (event) => {
      event.preventDefault();
      const lines = event.deltaMode === 1 ? 16 : event.deltaMode === 2 ? 400 : 1;
      view.distance = Math.min(100, Math.max(1e-3, view.distance * Math.exp(event.deltaY * lines * 0.0015)));
      requestDraw();
    }, { passive: false });
    window.addEventListener('keydown', (event) => {
      if (event.target instanceof HTMLInputElement || event.target instanceof HTMLSelectElement) return;
      if (event.key === 'r' || event.key === 'R') { resetView(); requestDraw(); }
      else if (event.key === '+' || event.key === '=') setPointSize(state.pointSize + 0.5);
      else if (event.key === '-') setPointSize(state.pointSize - 0.5);
      else if (event.key === '0') showOnly(-1);
      else if (/^[1-9]$/.test(event.key) && Number(event.key) <= layers.length) showOnly(Number(event.key) - 1);
    });
    window.addEventListener('resize', requestDraw);
    canvas.addEventListener('webglcontextlost', (event) => { event.preventDefault(); fail(new Error('the WebGL context was lost')); });

    // ---- first frame, drawn now so that a screenshot taken after load shows it ----
    const requested = query.get('color') ?? data.colorBy;
    const initial = data.columns.findIndex((column) => column.name === requested);
    setPointSize(state.pointSize);
    updateCount();
    selectColumn(initial);
    draw();
    const error = gl.getError();
    if (error !== gl.NO_ERROR) throw new Error('WebGL error 0x' + error.toString(16) + ' while drawing');
    if (!failed) {
      setStatus('ready', `ready: WebGL ${context.version}, ${$('pcflow-count').textContent}`);
      statusElement.dataset.shown = String(totalShown);
    }
  }

  try {
    start();
  } catch (error) {
    fail(error);
  }
})();
