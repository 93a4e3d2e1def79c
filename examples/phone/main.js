// Your phone's orientation: the W3C DeviceOrientation angles α, β, γ are Euler angles of the
// intrinsic sequence Z-X'-Y'' (angles.js), measured by the phone's own sensor. The page draws
// a phone in the Earth frame (x east, y north, z up), turned as the phone in the reader's hand
// (or by the sliders, without a sensor), with the quaternion, the matrix, the gyrogl call, and
// the gimbal lock of an upright phone (β = ±90°). The test hook adds demo.sensor and
// demo.deviceQuaternion (test/browser/demo-phone.test.js).
import { startDemo } from '../common/demo.js';
import { upper3x3, fmt } from '../common/format.js';
import { quaternionReadout } from '../common/readouts.js';
import { notesLinks } from '../common/notes.js';
import { el } from '../common/dom.js';
import { symbolicEulerMatrix, matrixToLatex } from '../common/symbolic.js';
import { Transform, Mat4, Quat, GridHelper } from '../../src/index.js';
import { w3cRanges, deviceQuaternion, screenQuaternion, lockSign, W3C_SEQUENCE } from './angles.js';
import { listenToSensor, needsPermission, screenAngle } from './sensor.js';
import { createPhone } from './phone-model.js';
import { describePhone } from './words.js';
import './phone.css';

// The scene is y-up (the library's camera and orbit); the Earth frame is z-up. Rx(−90°) takes
// Earth's x (east), y (north), z (up) to the scene's x, −z, y.
const EARTH_IN_SCENE = Object.freeze([-Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
// The URL follows a live sensor at most this often (ms): a link to share, not a history flood.
const HASH_EVERY_MS = 1000;

const q = new Quat();
const qScreen = new Quat();
const m = new Mat4();
const FORMULAS = [
  `R = R_z(\\alpha)\\,R_x(\\beta)\\,R_y(\\gamma)`,
  `R = ${matrixToLatex(symbolicEulerMatrix(W3C_SEQUENCE))}`,
  `c_i = \\cos\\theta_i,\\; s_i = \\sin\\theta_i,\\quad (\\theta_1, \\theta_2, \\theta_3) = (\\alpha, \\beta, \\gamma)`,
  `\\beta = \\pm 90^\\circ:\\quad R_z(\\alpha)\\,R_x(\\pm 90^\\circ)\\,R_y(\\gamma) = R_z(\\alpha \\pm \\gamma)\\,R_x(\\pm 90^\\circ)`,
];

const STATUS = {
  live: { en: 'live: your phone’s sensor turns the picture', zh: '实时：你的手机传感器在转动画面' },
  none: { en: 'no sensor: no orientation event came, so the sliders turn the phone', zh: '没有传感器：没有收到姿态事件，由滑块转动手机' },
  denied: { en: 'refused: the browser was not allowed to read the motion sensor; the sliders turn the phone', zh: '已拒绝：浏览器未获准读取运动传感器；由滑块转动手机' },
};

const NOTICE = {
  policy: {
    en: 'This page is inside a frame that may not read the motion sensor: use the α, β, γ sliders. (The frame’s page can allow it: <iframe allow="accelerometer; gyroscope; magnetometer">, as the Embed button writes it.)',
    zh: '本页位于一个不允许读取运动传感器的框架中：请使用 α、β、γ 滑块。（框架所在的网页可以允许它：<iframe allow="accelerometer; gyroscope; magnetometer">，“嵌入”按钮给出的代码就是这样写的。）',
  },
  none: {
    en: 'No orientation sensor answered (a desktop, or a page not opened over https). Use the α, β, γ sliders; on a phone, see the README for opening this page over https.',
    zh: '没有姿态传感器响应（桌面电脑，或页面不是通过 https 打开的）。请使用 α、β、γ 滑块；在手机上打开本页的方法见 README（需 https）。',
  },
  denied: {
    en: 'Motion access was refused, so the page cannot read the sensor. The sliders still work. To allow it, reload the page and tap “Use my phone’s sensor” again (on iOS: Settings › Safari › Motion & Orientation Access).',
    zh: '运动与方向访问被拒绝，页面无法读取传感器。滑块仍然可用。若要允许，请重新加载页面并再次点按“使用手机传感器”（iOS：设置 › Safari › 运动与方向访问）。',
  },
};

const LOCK_TEXT = (sign, a, g) => {
  const sum = sign > 0 ? a + g : a - g;
  const name = sign > 0 ? 'α + γ' : 'α − γ';
  const value = `${fmt(((sum % 360) + 360) % 360, 1)}°`;
  return {
    en: `upright (β = ${sign > 0 ? '' : '−'}90°): α and γ both turn about Earth’s z, only ${name} = ${value} is defined; the browser may report the same pose with other α and γ`,
    zh: `竖直（β = ${sign > 0 ? '' : '−'}90°）：α 与 γ 都绕地球的 z 轴转动，只有 ${name} = ${value} 有意义；浏览器可能用另一组 α、γ 报告同一姿态`,
  };
};

const angleLabel = (en, zh) => ({ en, zh });

startDemo({
  name: 'phone',
  text: {
    en: {
      title: 'Your phone’s orientation',
      lead: 'Your phone measures its own orientation as three Euler angles: the DeviceOrientation event gives α about z, then β about the new x, then γ about the newest y (intrinsic Z-X′-Y″), from the phone’s frame to the Earth’s (x east, y north, z up): R = Rz(α)·Rx(β)·Ry(γ).',
      try: [
        'On a phone: lay it flat on the table (β = γ = 0), then turn it like a compass: only α changes.',
        'Tip the top up towards you: β grows. Roll it to the side: γ changes, within ±90°.',
        'Stand the phone upright (β = 90°) and turn it: α and γ now jitter and jump, because both turn about the same vertical axis. That is gimbal lock, measured by a real sensor.',
        'Without a sensor, move the sliders: set β to 90° and compare α = 120°, γ = 30° with α = 150°, γ = 0°: the same pose.',
      ],
      see: [
        'The phone’s own frame: x to the right of the screen, y to its top (the speaker), z out of the screen. The axes drawn are the Earth’s: x east, y north, z up, over a horizontal floor.',
        'The quaternion and the matrix have no trouble at β = ±90°; only the angles do.',
        'The orange arrow on the screen points to where this page has its top: turning the page to landscape turns it by the screen’s angle, q_screen = q · Rz(−angle).',
        'α from deviceorientation is often measured from where the phone pointed when the page opened, not from north; deviceorientationabsolute, where the browser has it, is measured from north.',
      ],
      canvasLabel: 'A phone, turned by the three DeviceOrientation angles, in the Earth frame',
    },
    zh: {
      title: '你的手机的姿态',
      lead: '手机用三个欧拉角测量自己的姿态：DeviceOrientation 事件给出先绕 z 轴的 α、再绕新 x 轴的 β、最后绕最新 y 轴的 γ（内旋 Z-X′-Y″），把手机坐标系转到地球坐标系（x 向东，y 向北，z 向上）：R = Rz(α)·Rx(β)·Ry(γ)。',
      try: [
        '在手机上：把它平放在桌上（β = γ = 0），再像指南针一样转动：只有 α 在变。',
        '把手机顶端朝你抬起：β 增大。向一侧翻转：γ 改变，范围在 ±90° 以内。',
        '把手机竖起来（β = 90°）再转动：α 和 γ 开始抖动、跳变，因为两者都绕同一根竖直轴转动。这就是万向节死锁，由真实的传感器测得。',
        '没有传感器时拖动滑块：把 β 设为 90°，比较 α = 120°、γ = 30° 与 α = 150°、γ = 0°：姿态完全相同。',
      ],
      see: [
        '手机自身的坐标系：x 指向屏幕右侧，y 指向顶端（听筒），z 垂直屏幕向外。画出的坐标轴是地球的：x 向东，y 向北，z 向上，下方是水平的地面网格。',
        '四元数和矩阵在 β = ±90° 处毫无问题，出问题的只是角度。',
        '屏幕上的橙色箭头指向本页内容的上方：把页面转成横屏，它会按屏幕角度转动，q_screen = q · Rz(−angle)。',
        'deviceorientation 的 α 往往从页面打开时手机所指的方向量起，而不是从北方；浏览器若有 deviceorientationabsolute，则从北方量起。',
      ],
      canvasLabel: '在地球坐标系中按三个 DeviceOrientation 角转动的手机',
    },
  },
  params: {
    alpha: { type: 'number', min: 0, max: 360, step: 1, default: 0, label: angleLabel('alpha: about z (up) °', 'α：绕 z 轴（竖直）°') },
    beta: { type: 'number', min: -180, max: 180, step: 1, default: 0, label: angleLabel('beta: about x′ (tip) °', 'β：绕 x′ 轴（前后倾）°') },
    gamma: { type: 'number', min: -90, max: 90, step: 1, default: 0, label: angleLabel('gamma: about y″ (roll) °', 'γ：绕 y″ 轴（左右倾）°') },
  },
  // The slider's ends are the same rotations as the event's range ends (angles.js): the state
  // stays in the event's ranges, as an event's angles do.
  beforeSet(partial, state) {
    if (!('alpha' in partial || 'beta' in partial || 'gamma' in partial)) return;
    const [alpha, beta, gamma] = w3cRanges(partial.alpha ?? state.alpha, partial.beta ?? state.beta, partial.gamma ?? state.gamma);
    for (const [key, v] of Object.entries({ alpha, beta, gamma })) if (v !== (partial[key] ?? state[key])) partial[key] = v;
  },
  // From the south-east, above: a phone lying flat with its top to the north is seen as it
  // lies on a table in front of the reader.
  view: { position: [3.4, 3.8, 6.6], fov: 35, axesSize: 2, axesQuaternion: EARTH_IN_SCENE },

  init(ctx) {
    const earth = new Transform();
    earth.quaternion.set(...EARTH_IN_SCENE);
    earth.setParent(ctx.scene);
    // A floor parallel to the horizontal plane (east, north), just below the phone in any pose
    // (its half diagonal is 1): where the phone lies flat at β = γ = 0.
    const ground = new GridHelper(ctx.gl, { size: 4, divisions: 8 });
    ground.position.set(0, -1.05, 0);
    ground.setParent(ctx.scene);
    const { phone, screenUp } = createPhone(ctx.gl);
    phone.setParent(earth);
    ctx.screenUp = screenUp;
    ctx.screenAngle = screenAngle();
    ctx.compass = null;
    ctx.demo.sensor = 'none';
    ctx.demo.deviceQuaternion = [0, 0, 0, 1];
    ctx.demo.screenQuaternion = [0, 0, 0, 1];
    ctx.updateNotes = notesLinks([
      { anchor: 'euler-conventions', label: { en: 'the 24 conventions', zh: '24 种顺规' } },
      { anchor: 'gimbal-lock', label: { en: 'gimbal lock', zh: '万向节死锁' } },
      { anchor: 'quaternions', label: { en: 'quaternions', zh: '四元数' } },
    ]);
    ctx.code = buildCodeBox();
    listen(ctx);
    return { mesh: phone };
  },

  actions: [
    {
      id: 'permission',
      label: { en: 'Use my phone’s sensor', zh: '使用手机传感器' },
      run: (ctx) => ctx.requestPermission(),
    },
  ],

  apply(state, ctx) {
    const { demo, mesh } = ctx;
    deviceQuaternion(q, state.alpha, state.beta, state.gamma);
    demo.deviceQuaternion = Array.from(q);
    mesh.quaternion.set(q[0], q[1], q[2], q[3]);
    screenQuaternion(qScreen, q, ctx.screenAngle);
    demo.screenQuaternion = Array.from(qScreen);
    ctx.screenUp.rotation.set(0, 0, (-ctx.screenAngle * Math.PI) / 180);
    mesh.updateMatrixWorld(true);
    showPermissionButton(ctx);
  },

  poseText: (state) => describePhone(state.alpha, state.beta, state.gamma),

  readouts(state, ctx) {
    const { demo } = ctx;
    ctx.updateNotes(ctx.t);
    writeCode(ctx.code, state, demo.deviceQuaternion, ctx.t);
    deviceMatrix(m, demo.deviceQuaternion);
    const sign = lockSign(state.beta);
    const list = [
      {
        id: 'sensor',
        kind: 'text',
        wide: true,
        className: demo.sensor === 'live' ? 'value ok' : 'value warn',
        label: { en: 'sensor', zh: '传感器' },
        value: STATUS[demo.sensor],
      },
      {
        id: 'angles',
        kind: 'text',
        wide: true,
        label: { en: demo.sensor === 'live' ? 'the last event, as delivered' : 'the angles', zh: demo.sensor === 'live' ? '最近一次事件（原样）' : '角度' },
        value: `α = ${fmt(state.alpha, 1)}°   β = ${fmt(state.beta, 1)}°   γ = ${fmt(state.gamma, 1)}°`,
      },
      quaternionReadout({ id: 'quaternion', label: { en: 'device quaternion in the Earth frame (x, y, z, w)', zh: '地球坐标系中的设备四元数 (x, y, z, w)' }, value: demo.deviceQuaternion }),
      { id: 'matrix', kind: 'matrix', size: 3, label: { en: 'R: device → Earth (columns: the phone’s x, y, z)', zh: 'R：设备 → 地球（各列：手机的 x、y、z）' }, value: upper3x3(m) },
      {
        id: 'screen',
        kind: 'text',
        label: { en: 'screen turned', zh: '屏幕转角' },
        value: { en: `${ctx.screenAngle}° (${ctx.screenAngle % 180 ? 'landscape' : 'portrait'})`, zh: `${ctx.screenAngle}°（${ctx.screenAngle % 180 ? '横屏' : '竖屏'}）` },
      },
      {
        id: 'lock',
        kind: 'text',
        wide: true,
        className: sign ? 'value warn' : 'value ok',
        label: { en: 'gimbal lock', zh: '万向节死锁' },
        value: sign ? LOCK_TEXT(sign, state.alpha, state.gamma) : { en: 'free: α, β, γ each turn about a different axis', zh: '未锁定：α、β、γ 各绕不同的轴转动' },
      },
    ];
    if (ctx.compass !== null) {
      list.push({
        id: 'compass',
        kind: 'text',
        wide: true,
        label: { en: 'compass (deviceorientationabsolute)', zh: '罗盘（deviceorientationabsolute）' },
        value: { en: `α from north = ${fmt(ctx.compass, 1)}°`, zh: `从北方量起的 α = ${fmt(ctx.compass, 1)}°` },
      });
    }
    return list;
  },

  // The same formulas for every pose (typeset once): the product, its matrix, and what it
  // becomes for a phone standing upright.
  formula: () => FORMULAS,
});

/** The device's rotation matrix from its quaternion, as a 4x4 (column-major). */
function deviceMatrix(out, quaternion) {
  return out.fromQuaternion(quaternion);
}

/** Starts listening to the sensor; every usable event is the state, as delivered. */
function listen(ctx) {
  let hashTimer = 0;
  const writeHashSoon = () => {
    if (hashTimer) return;
    hashTimer = window.setTimeout(() => {
      hashTimer = 0;
      ctx.writeHash();
    }, HASH_EVERY_MS);
  };
  const sensor = listenToSensor({
    angles(angles) {
      // The hook is current as soon as the event arrives, before the frame draws it.
      ctx.demo.deviceQuaternion = Array.from(deviceQuaternion(q, angles.alpha, angles.beta, angles.gamma));
      ctx.set(angles, { hash: false });
      writeHashSoon();
    },
    compass(alpha) {
      ctx.compass = alpha;
    },
    status(status, why) {
      ctx.demo.sensor = status;
      if (ctx.sensorNotice) ctx.sensorNotice.remove();
      ctx.sensorNotice = status === 'live' ? null : ctx.notice(NOTICE[why ?? status]);
      ctx.set({});
    },
    screen(angle) {
      ctx.screenAngle = angle;
      ctx.set({});
    },
  });
  ctx.requestPermission = () => sensor.requestPermission();
}

/** The permission button: only where the browser asks first, and only while no event came. */
function showPermissionButton(ctx) {
  const button = /** @type {HTMLButtonElement | null} */ (document.querySelector('[data-action="permission"]'));
  if (button) button.hidden = !needsPermission() || ctx.demo.sensor === 'live';
}

/** The gyrogl call that turns the event's angles into the quaternion, under the formulas. */
function buildCodeBox() {
  const box = el('section', { className: 'phone-code' });
  document.querySelector('.panel .formula').after(box);
  const heading = box.appendChild(el('h2'));
  const pre = box.appendChild(el('pre'));
  pre.tabIndex = 0;
  const code = pre.appendChild(el('code'));
  return { heading, code, pre };
}

function writeCode(box, state, quaternion, t) {
  box.heading.textContent = t({ en: 'The same in gyrogl', zh: '用 gyrogl 写出来' });
  box.pre.setAttribute('aria-label', t({ en: 'gyrogl code for this pose', zh: '此姿态的 gyrogl 代码' }));
  const deg = (v) => String(Math.round(v * 1e4) / 1e4);
  box.code.textContent = [
    "import { Quat, quatFromEuler } from 'gyrogl/math';",
    '',
    'const DEG = Math.PI / 180;',
    t({ en: "// W3C DeviceOrientation: intrinsic Z-X'-Y'' = gyrogl's 'ZXY'", zh: "// W3C DeviceOrientation：内旋 Z-X'-Y'' = gyrogl 的 'ZXY'" }),
    `const angles = [${deg(state.alpha)} * DEG, ${deg(state.beta)} * DEG, ${deg(state.gamma)} * DEG];`,
    "const q = quatFromEuler(new Quat(), angles, 'ZXY');",
    `// q = [${Array.from(quaternion, (v) => fmt(v, 4)).join(', ')}]`,
  ].join('\n');
}
