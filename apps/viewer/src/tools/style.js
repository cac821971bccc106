// The tools' overlay styles (legend, measurement labels), added once.
const CSS = `
.tools-legend { position: fixed; top: 60px; left: 8px; z-index: 2; background: rgb(0 0 0 / 0.7);
	border-radius: 3px; padding: 4px 8px; max-height: 60vh; overflow: auto; font-size: 11px; }
.tools-legend:empty { display: none; }
.tools-legend label { display: flex; align-items: center; gap: 4px; white-space: nowrap; cursor: pointer; }
.tools-legend .swatch { width: 10px; height: 10px; border-radius: 2px; flex: none; }
.tools-legend .ramp { width: 160px; height: 10px; border-radius: 2px; margin: 2px 0; }
.tools-legend .ramp-labels { display: flex; justify-content: space-between; }
.tools-label { position: fixed; z-index: 2; transform: translate(-50%, -130%); pointer-events: none;
	background: rgb(0 0 0 / 0.75); color: #ffe066; border-radius: 3px; padding: 1px 5px;
	font: 11px/1.3 ui-monospace, monospace; white-space: nowrap; }
`;

let added = false;
export function addToolStyles() {
	if (added) return;
	added = true;
	const style = document.createElement('style');
	style.textContent = CSS;
	document.head.append(style);
}
