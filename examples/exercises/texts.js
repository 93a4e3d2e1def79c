// The exercises page's words, in English and Chinese, and the failing case written out as a
// teacher would show it: the call, what was expected, what the code returned.

/** @typedef {{ en: string, zh: string }} Text */

const both = (en, zh) => ({ en, zh });

export const TEXT = {
  frame: {
    en: {
      title: 'Write the code',
      lead: 'Write the lesson’s functions yourself. Run draws your result (solid) beside the right one (the blue ghost); Check tries your function on 24 cases and tells you the first one that fails, and why.',
      canvasLabel: 'Your result beside the reference',
      try: [
        'Start with the elementary rotations: press Check on the starter to see what is asked for.',
        'Run, then drag the sliders: your airplane follows your code, the ghost the right answer.',
        'Stuck? Hint shows one step at a time; Show solution puts a worked answer in the editor.',
      ],
      see: ['Where your airplane and the ghost part, your formula and the lesson’s differ.', 'Your code runs in a separate worker: an endless loop is stopped after 3 s and the page keeps working.'],
    },
    zh: {
      title: '动手写代码',
      lead: '亲手写出本课的函数。“运行”把你的结果（实体）画在正确结果（蓝色虚影）旁边；“检查”用 24 个用例测试你的函数，并指出第一个不通过的用例及其原因。',
      canvasLabel: '你的结果与参考答案并排',
      try: ['从基本旋转开始：对初始代码按“检查”，看看题目要求什么。', '按“运行”，再拖动滑块：你的飞机跟随你的代码，虚影跟随正确答案。', '卡住了？“提示”一次给出一步；“显示答案”把一个完整解答放进编辑器。'],
      see: ['你的飞机与虚影分开的地方，就是你的公式与课程公式不同之处。', '你的代码在单独的 worker 中运行：死循环 3 秒后会被终止，页面照常可用。'],
    },
  },
  list: both('Exercises', '练习'),
  notes: both('Notes: this part of the lesson →', '讲义：本课相关章节 →'),
  editorLabel: both('Your code (Tab indents; Escape, then Tab leaves the editor)', '你的代码（Tab 缩进；先按 Escape 再按 Tab 离开编辑器）'),
  run: both('Run', '运行'),
  check: both('Check', '检查'),
  reset: both('Reset', '重置'),
  hint: both('Hint', '提示'),
  solution: both('Show solution', '显示答案'),
  share: both('Share my code', '分享我的代码'),
  shareLabel: both('Link with your code (copy it for your teacher): ', '带有你代码的链接（复制给老师）：'),
  checking: both('Checking…', '正在检查……'),
  ran: both('Drawn: your result is the solid one, the right one the blue ghost.', '已绘制：实体是你的结果，蓝色虚影是正确结果。'),
  solutionShown: both('A worked solution is in the editor: read it, then press Check.', '编辑器里是一个完整解答：读懂它，再按“检查”。'),
  ghostLabel: both('The right answer’s matrix (ghost)', '正确答案的矩阵（虚影）'),
  mineLabel: both('Your result’s matrix', '你的结果的矩阵'),
  notRun: both('not run yet: press Run', '还没有运行：请按“运行”'),
  poseNotRun: both('Only the reference is drawn; press Run to draw your result.', '只画出了参考答案；按“运行”画出你的结果。'),
  poseSame: both('Your result and the reference are the same pose.', '你的结果与参考答案的姿态相同。'),
  poseDiffers: both('Your result differs from the reference.', '你的结果与参考答案不同。'),
  storage: both('Your code cannot be saved in this browser (storage is off or full): it lasts for this visit only.', '此浏览器无法保存你的代码（存储被禁用或已满）：代码只在本次访问中保留。'),
  /** @param {number} n */
  badLink: (n) => both(`The code in this link was not used: it is longer than ${n} characters or holds control characters.`, `没有使用此链接中的代码：它超过 ${n} 个字符或含有控制字符。`),
  fromLink: both('This code came with the link. It is saved here only once you edit it.', '这段代码来自链接。只有在你编辑之后才会保存在这里。'),
  /** @param {number} s */
  timeout: (s) => both(`stopped after ${s} s: an endless loop? Look for a loop whose condition never becomes false.`, `${s} 秒后被终止：是死循环吗？找一找条件永远不会变为假的循环。`),
  /** @param {string} fn */
  foreign: (fn) => both(`Your code called postMessage itself. The page decides the verdict from what ${fn} returns, so leave postMessage out.`, `你的代码自己调用了 postMessage。页面根据 ${fn} 的返回值判定对错，所以请去掉 postMessage。`),
  /** @param {{ fn: string, params: string[] }} e */
  missing: (e) =>
    both(
      `No function named ${e.fn} was found. Define function ${e.fn}(${e.params.join(', ')}) { … } (check the spelling and the capitals).`,
      `没有找到名为 ${e.fn} 的函数。请定义 function ${e.fn}(${e.params.join(', ')}) { … }（检查拼写和大小写）。`,
    ),
  /** @param {string} fn */
  cannotDraw: (fn) => both(`${fn} ran, but what it returned cannot be drawn: press Check to see why.`, `${fn} 运行了，但它的返回值无法绘制：按“检查”看原因。`),
  /** @param {number} n */
  passed: (n) => both(`✓ All ${n} cases pass. Solved!`, `✓ ${n} 个用例全部通过。完成！`),
  tooLong: (n) => both(`The code is too long for a link (over ${n} characters).`, `代码太长，无法放进链接（超过 ${n} 个字符）。`),
  at: (line, column) => both(`Line ${line}${column ? `, column ${column}` : ''}: `, `第 ${line} 行${column ? `第 ${column} 列` : ''}：`),
};

/** A value as the student would type it: numbers to 4 decimals, arrays in brackets, strings quoted. */
export function show(v, fmt) {
  if (typeof v === 'number') return fmt(v, 4);
  if (typeof v === 'string') return `'${v}'`;
  if (Array.isArray(v)) return `[${v.map((x) => show(x, fmt)).join(', ')}]`;
  if (v && typeof v === 'object' && 'kind' in v) return v.kind === 'huge' ? `[… ${v.length} entries]` : `(${v.kind})`;
  return String(v);
}

/**
 * The failing case in words: a heading and rows (call, expected, yours).
 * @param {{ fn: string, kind: string }} e
 * @param {{ cases: number, index: number, failure: { input: any[], expected: any, got: any } }} v
 * @param {(text: Text) => string} t
 * @param {(v: number, digits: number) => string} fmt
 */
export function failureText(e, v, t, fmt) {
  const call = `${e.fn}(${v.failure.input.map((a) => show(a, fmt)).join(', ')})`;
  const expected = e.kind === 'quat' ? both(' (or its negative, the same rotation)', '（或其相反数，同一个旋转）') : e.kind === 'angles' ? both(' (or any angles that give m back)', '（或任何能得回 m 的角度）') : both('', '');
  return {
    head: t(both(`✗ Case ${v.index + 1} of ${v.cases} fails:`, `✗ 第 ${v.index + 1} 个用例（共 ${v.cases} 个）不通过：`)),
    rows: [
      [t(both('call', '调用')), call],
      [t(both('expected', '应得')), `${show(v.failure.expected, fmt)}${t(expected)}`],
      [t(both('your code', '你的结果')), show(v.failure.got, fmt)],
    ],
  };
}
